// A rank >= 1 of an MPI run (experiments/run/mpi/cluster.h): a job server. It receives
// jobs from rank 0 (experiments/run/mpi/wire.h), plays them on its threads (as many as
// the run's --threads, else its cores) and sends their games back, a batch at a time or
// at once when it runs out of work; the jobs of a run rank 0 cancelled are dropped. It
// never parses the command and decides nothing about the run. Built only with MPI.
#pragma once

#ifdef PITCHLAB_HAVE_MPI

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "experiments/run/mpi/mpi_channel.h"
#include "experiments/run/mpi/wire.h"

namespace pitchlab {

class JobServer {
 public:
  explicit JobServer(int rank) : rank_(rank), decoder_(rank) {}
  // Stops the players (each finishes its game first).
  ~JobServer();
  JobServer(const JobServer&) = delete;
  JobServer& operator=(const JobServer&) = delete;
  // Serves until rank 0 says stop; returns the exit code. Throws std::runtime_error on
  // an MPI failure or a message it does not understand.
  int Serve();

 private:
  struct QueuedJob {
    std::uint64_t run;
    std::int64_t id;
    std::string bytes;  // decoded by the player that takes it
  };
  void StartPlayers(int threads);
  void PlayerLoop();
  // Takes the jobs of a kJobs message.
  void Enqueue(WireReader& r);
  // Sends the finished games when due; true when it sent.
  bool SendFinished(Outbox& outbox);

  int rank_;
  JobDecoder decoder_;
  std::mutex mu_;
  std::condition_variable wake_;
  std::deque<QueuedJob> queue_;
  // Finished, not sent yet: (run, id, encoded outcome).
  std::vector<std::tuple<std::uint64_t, std::int64_t, std::string>> finished_;
  std::uint64_t cancelled_ = 0;  // runs up to this one are over
  bool shutdown_ = false;
  std::vector<std::thread> players_;
  int batch_ = 1;  // games per result message
};

}  // namespace pitchlab

#endif
