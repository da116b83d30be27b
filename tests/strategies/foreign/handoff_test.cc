// The handoff between pitchlab and its team hosts (strategies/foreign/handoff.h), here
// between two threads of one process (the futex is the shared kind, which works the
// same within one process): every call's data arrives with its sequence number and
// every answer with its own, whether the waiter spins or sleeps; a wait ends at its
// deadline or when the socket hangs up; the spin limit follows the peer; a waiter whose
// peer is slow sleeps instead of spinning.
#include "strategies/foreign/handoff.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <thread>

#include "strategies/foreign/host_protocol.h"

namespace pitchlab::simurosot::host {
namespace {

using Clock = std::chrono::steady_clock;
constexpr Clock::time_point kNever = Clock::time_point::max();

// A socket pair: [0] the waiter's end (the liveness channel), [1] the peer's.
struct SocketPair {
  SocketPair() { EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds.data()), 0); }
  ~SocketPair() {
    for (int fd : fds) {
      if (fd >= 0) close(fd);
    }
  }
  void CloseWaitersPeer() {
    close(fds[1]);
    fds[1] = -1;
  }
  std::array<int, 2> fds{-1, -1};
};

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A host that answers each call with the call's data plus one, `pause` after it
// arrives (0: at once).
void Serve(Shared* shared, int socket, int calls, std::chrono::microseconds pause) {
  Handoff& h = shared->handoff;
  Spinner spinner;
  for (std::uint32_t n = 1; n <= static_cast<std::uint32_t>(calls); ++n) {
    if (WaitFor(h.call, h.host_sleeping, n, kNever, kHostSlice, socket, spinner) !=
        WaitResult::kReady) {
      return;
    }
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
    shared->block.seed += 1;
    h.status = h.command == kDecide ? kOk : kThrew;
    Publish(h.answer, h.parent_sleeping, n);
  }
}

// `calls` round trips; each answer must be the one to its own call.
void RoundTrips(int calls, std::chrono::microseconds pause) {
  auto shared = std::make_unique<Shared>();
  SocketPair host_end, parent_end;  // the host's liveness channel, the parent's
  std::thread host(Serve, shared.get(), host_end.fds[0], calls, pause);
  Handoff& h = shared->handoff;
  Spinner spinner;
  for (std::uint32_t n = 1; n <= static_cast<std::uint32_t>(calls); ++n) {
    shared->block.seed = 1000 * n;
    h.command = kDecide;
    Publish(h.call, h.host_sleeping, n);
    if (WaitFor(h.answer, h.parent_sleeping, n, Clock::now() + std::chrono::seconds(10),
                kParentSlice, parent_end.fds[0], spinner) != WaitResult::kReady) {
      ADD_FAILURE() << "no answer to call " << n;
      break;
    }
    if (shared->block.seed != 1000 * n + 1 || h.status != kOk) {
      ADD_FAILURE() << "call " << n << " answered " << shared->block.seed << ", status "
                    << static_cast<int>(h.status);
      break;
    }
  }
  host_end.CloseWaitersPeer();  // a host still waiting (after a failure) returns
  host.join();
}

TEST(HandoffTest, EveryAnswerCarriesItsCallsDataWhenBothSidesSpin) {
  RoundTrips(20000, std::chrono::microseconds(0));
}

TEST(HandoffTest, EveryAnswerCarriesItsCallsDataWhenTheWaiterSleeps) {
  // 300 µs per call: past any spin, so the parent sleeps on the futex every time.
  RoundTrips(200, std::chrono::microseconds(300));
}

TEST(HandoffTest, AWaitEndsAtItsDeadline) {
  Shared shared;
  SocketPair peer;
  Spinner spinner;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(30);
  EXPECT_EQ(WaitFor(shared.handoff.answer, shared.handoff.parent_sleeping, 1, deadline,
                    kParentSlice, peer.fds[0], spinner),
            WaitResult::kTimedOut);
  EXPECT_GE(Clock::now(), deadline);
}

TEST(HandoffTest, AWaitEndsWhenThePeersEndOfTheSocketCloses) {
  Shared shared;
  SocketPair peer;
  Spinner spinner;
  std::thread closer([&peer] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    peer.CloseWaitersPeer();
  });
  // Without the socket it would wait the whole minute.
  EXPECT_EQ(
      WaitFor(shared.handoff.answer, shared.handoff.parent_sleeping, 1,
              Clock::now() + std::chrono::minutes(1), kParentSlice, peer.fds[0], spinner),
      WaitResult::kHungUp);
  closer.join();
}

TEST(HandoffTest, AValueAlreadyThereEndsTheWaitAtOnceAndAnOldOneDoesNot) {
  Shared shared;
  SocketPair peer;
  Spinner spinner;
  shared.handoff.answer.store(7);
  EXPECT_EQ(WaitFor(shared.handoff.answer, shared.handoff.parent_sleeping, 7, kNever,
                    kParentSlice, peer.fds[0], spinner),
            WaitResult::kReady);
  EXPECT_EQ(WaitFor(shared.handoff.answer, shared.handoff.parent_sleeping, 8,
                    Clock::now() + std::chrono::milliseconds(5), kParentSlice,
                    peer.fds[0], spinner),
            WaitResult::kTimedOut);
}

TEST(HandoffTest, TheSpinLimitFollowsThePeer) {
  Spinner s;
  for (int i = 0; i < 20; ++i) s.Missed();
  EXPECT_EQ(s.limit(), Spinner::kMin);
  s.Caught(500);  // a peer that answers after 500 iterations: spin twice as long
  EXPECT_EQ(s.limit(), 1000);
  for (int i = 0; i < 200; ++i) s.Caught(10);  // then a faster one: drifts down
  EXPECT_EQ(s.limit(), Spinner::kMin);
  s.Caught(100000);
  EXPECT_EQ(s.limit(), Spinner::kMax);
  // Every kProbeEvery-th wait may spin to kMax whatever the limit.
  for (int i = 0; i < 20; ++i) s.Missed();
  int probes = 0;
  for (int i = 0; i < 10 * Spinner::kProbeEvery; ++i) {
    const int budget = s.Budget();
    EXPECT_TRUE(budget == Spinner::kMin || budget == Spinner::kMax) << budget;
    probes += budget == Spinner::kMax ? 1 : 0;
  }
  EXPECT_EQ(probes, 10);
}

TEST(HandoffTest, AWaiterWhosePeerIsSlowSleepsInsteadOfSpinning) {
  // 50 calls of 4 ms each: 200 ms of waiting. Spinning through it would cost about as
  // much CPU time as it took; sleeping costs the spins before the limit fell and the
  // wake-ups between slices.
  auto shared = std::make_unique<Shared>();
  SocketPair host_end, parent_end;
  constexpr int kCalls = 50;
  std::thread host(Serve, shared.get(), host_end.fds[0], kCalls,
                   std::chrono::microseconds(4000));
  Handoff& h = shared->handoff;
  Spinner spinner;
  const double cpu_start = ThreadCpuSeconds();
  const Clock::time_point start = Clock::now();
  int answered = 0;
  for (std::uint32_t n = 1; n <= kCalls; ++n) {
    h.command = kDecide;
    Publish(h.call, h.host_sleeping, n);
    if (WaitFor(h.answer, h.parent_sleeping, n, Clock::now() + std::chrono::seconds(10),
                kParentSlice, parent_end.fds[0], spinner) != WaitResult::kReady) {
      break;
    }
    ++answered;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu = ThreadCpuSeconds() - cpu_start;
  host_end.CloseWaitersPeer();
  host.join();
  EXPECT_EQ(answered, kCalls);
  EXPECT_LT(cpu, 0.1 * wall) << "CPU " << cpu << " s in " << wall << " s of waiting";
  EXPECT_EQ(spinner.limit(), Spinner::kMin);
}

}  // namespace
}  // namespace pitchlab::simurosot::host
