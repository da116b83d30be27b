// The handoff of a call between pitchlab and pitchlab-team-host through shared memory:
// publish a sequence number, wait for one -- spin briefly, then sleep on a futex in
// slices, looking at the liveness socket between slices. What it means and the memory
// ordering: host_protocol.h. Header-only and Linux-only: both sides (child_library.cc,
// team_host_main.cc) compile it, and the host links nothing of pitchlab.
#pragma once

#include <linux/futex.h>
#include <poll.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>

namespace pitchlab::simurosot::host {

inline void CpuPause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// The futex word is the atomic's own 32 bits (std::atomic<std::uint32_t> is lock-free
// and address-free: host_protocol.h asserts it). Not FUTEX_*_PRIVATE: two processes.
inline std::uint32_t* FutexWord(std::atomic<std::uint32_t>* word) {
  return reinterpret_cast<std::uint32_t*>(word);
}

// Sleeps while *word == value, at most `timeout`; returns early on a wake, a signal or
// a spurious wake-up (the caller looks again).
inline void FutexWait(std::atomic<std::uint32_t>* word, std::uint32_t value,
                      std::chrono::nanoseconds timeout) {
  const std::int64_t ns = std::max<std::int64_t>(1, timeout.count());
  const timespec ts{static_cast<time_t>(ns / 1000000000),
                    static_cast<long>(ns % 1000000000)};
  syscall(SYS_futex, FutexWord(word), FUTEX_WAIT, value, &ts, nullptr, 0);
}

inline void FutexWake(std::atomic<std::uint32_t>* word) {
  syscall(SYS_futex, FutexWord(word), FUTEX_WAKE, 1, nullptr, nullptr, 0);
}

// True when the other end of the socket `fd` has closed (its process is gone or ended
// the game): the socket carries no data, so readable means end of file.
inline bool HungUp(int fd) {
  pollfd p{fd, POLLIN, 0};
  int rc;
  do {
    rc = poll(&p, 1, 0);
  } while (rc < 0 && errno == EINTR);
  return rc < 0 ||
         (rc == 1 && (p.revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL)) != 0);
}

// Stores `value` into `word` (seq_cst: a release of everything written before) and
// wakes the waiter if it said it may sleep.
inline void Publish(std::atomic<std::uint32_t>& word,
                    std::atomic<std::uint32_t>& sleeping, std::uint32_t value) {
  word.store(value, std::memory_order_seq_cst);
  if (sleeping.load(std::memory_order_seq_cst) != 0) FutexWake(&word);
}

// How long a waiter spins before it sleeps, in iterations of CpuPause (about 18 ns each
// on the AMD EPYC this was measured on, 10 to 40 ns on others), learnt from the waits
// that went before. Spinning pays only while the peer runs on another core; when it
// does not (a library that thinks, a busy machine: in a tournament on 2 threads, two
// games and four hosts share 2 cores), a spinning waiter takes the core the peer or
// another game would use (always spinning kMax made such a tournament 3.4 times slower
// than the socket round trip did). So: a wait that ends while spinning after n
// iterations sets the limit to 2n if that is more, else lets it drift down towards 2n
// (by an eighth of the gap, rounded up); a wait that has to sleep takes a quarter off
// (down to kMin, under a microsecond; halving gave up too fast on a fast peer's odd
// slow tick: about 5 against 4 µs per call in isolation_bench). Every kProbeEvery-th
// wait spins up to kMax (about 40 µs here) whatever the limit, so that a peer that has
// become fast is noticed again: where spinning never pays, that costs kMax /
// kProbeEvery iterations per wait. The figures: docs/performance.md.
class Spinner {
 public:
  static constexpr int kMin = 32;
  static constexpr int kMax = 2048;
  static constexpr int kProbeEvery = 64;

  int limit() const { return limit_; }
  // How many iterations the next wait may spin.
  int Budget() { return ++waits_ % kProbeEvery == 0 ? kMax : limit_; }
  // The wait ended while spinning, after `spun` iterations.
  void Caught(int spun) {
    const int want = std::clamp(2 * spun, kMin, kMax);
    limit_ = want > limit_ ? want : limit_ - (limit_ - want + 7) / 8;
  }
  // The wait had to sleep.
  void Missed() { limit_ = std::max(kMin, limit_ - limit_ / 4); }

 private:
  int limit_ = kMin;
  std::uint32_t waits_ = 0;
};

enum class WaitResult { kReady, kTimedOut, kHungUp };

// Waits until `word` holds `target` (then everything its publisher wrote before it is
// visible here: acquire). Spins (spinner), then sets `sleeping`, looks again and sleeps
// on the futex in slices of at most `slice`; between slices polls `socket`. kTimedOut
// when `deadline` (steady clock) passes first, kHungUp when the socket hangs up first.
inline WaitResult WaitFor(std::atomic<std::uint32_t>& word,
                          std::atomic<std::uint32_t>& sleeping, std::uint32_t target,
                          std::chrono::steady_clock::time_point deadline,
                          std::chrono::nanoseconds slice, int socket, Spinner& spinner) {
  using Clock = std::chrono::steady_clock;
  const int budget = spinner.Budget();
  for (int i = 0; i < budget; ++i) {
    if (word.load(std::memory_order_acquire) == target) {
      spinner.Caught(i);
      return WaitResult::kReady;
    }
    CpuPause();
  }
  spinner.Missed();
  WaitResult result = WaitResult::kReady;
  for (;;) {
    // seq_cst store then seq_cst load, against the publisher's store then load.
    sleeping.store(1, std::memory_order_seq_cst);
    const std::uint32_t seen = word.load(std::memory_order_seq_cst);
    if (seen == target) break;
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      result = WaitResult::kTimedOut;
      break;
    }
    FutexWait(&word, seen,
              std::min<Clock::duration>(
                  std::chrono::duration_cast<Clock::duration>(slice), deadline - now));
    if (word.load(std::memory_order_acquire) == target) break;
    if (HungUp(socket)) {
      result = WaitResult::kHungUp;
      break;
    }
  }
  sleeping.store(0, std::memory_order_relaxed);
  return result;
}

}  // namespace pitchlab::simurosot::host
