// What both sides of an MPI run use to talk (experiments/run/mpi/cluster.h): the message
// tags, non-blocking sends that keep their bytes, a look for the next message, and the
// backoff that keeps a polling thread nearly idle. Built only with MPI.
#pragma once

#ifdef PITCHLAB_HAVE_MPI

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <list>
#include <optional>
#include <string>
#include <utility>

namespace pitchlab {

// kJobs: rank 0 -> a rank, jobs to play; kResults: back, their games; kCancel: a run is
// over, drop its jobs; kShutdown: stop serving; kBye: a rank's last message.
enum MpiTag : int { kJobs = 1, kResults = 2, kCancel = 3, kShutdown = 4, kBye = 5 };

// Throws std::runtime_error naming `what` and MPI's message unless `code` is success.
void CheckMpi(int code, const char* what);

// This thread's CPU time (s), to the nanosecond (getrusage counts in scheduler ticks,
// too coarse for the microseconds a message takes).
double ThreadCpuSeconds();

// How long a polling thread sleeps between looks at its messages: briefly after
// something happened, up to 4 ms while nothing does, so that it costs its rank almost
// no CPU (Open MPI's blocking calls would spin) while games last seconds.
class Backoff {
 public:
  void Reset() { wait_ = kMin; }
  std::chrono::microseconds Next() {
    const auto w = wait_;
    wait_ = std::min(2 * wait_, kMax);
    return w;
  }

 private:
  static constexpr std::chrono::microseconds kMin{100}, kMax{4000};
  std::chrono::microseconds wait_ = kMin;
};

// Sends without blocking, keeping each message's bytes until MPI is done with them (a
// blocking send of a large message could wait for a rank that is itself sending). One
// thread at a time.
class Outbox {
 public:
  void Send(int to, int tag, std::string bytes);
  void Reap();     // forgets the sends that are done
  void WaitAll();  // waits for every send
  std::int64_t messages() const { return messages_; }

 private:
  struct Sent {
    MPI_Request request;
    std::string bytes;
  };
  std::list<Sent> sent_;
  std::int64_t messages_ = 0;
};

// The next message from `from` (MPI_ANY_SOURCE for any rank) if one is there.
std::optional<std::pair<MPI_Status, std::string>> ReceiveMpi(int from);

}  // namespace pitchlab

#endif
