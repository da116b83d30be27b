// A run's games over MPI ranks: `mpirun -np N pitchlab <command> ...` (or srun).
//
// Rank 0 runs the command exactly as a single process does -- it parses the config,
// owns the game stream (the checkpoint), the progress line and every output -- and
// plays games on its own threads too. Its batch runner (experiments/run/
// batch_runner.h) hands jobs to the other ranks through a RemotePlayer: each job goes
// over as everything needed to play it (experiments/run/mpi/wire.h), so ranks >= 1
// never parse the command; they serve jobs on their threads until rank 0 is done.
// Results come back bit for bit and reach the run's sink in job order, so every output
// is byte-identical to a single-process run of the same config and seed, whatever the
// number of ranks and threads, and a killed run resumes from its stream with any number
// of ranks. Jobs are handed out dynamically, in batches of one game per worker thread
// with two batches in flight per rank (PITCHLAB_MPI_BATCH=<games> sets the batch), so a
// rank never waits for rank 0 while rank 0 handles one message per batch.
//
// MPI is initialised only when the program was launched by mpirun or srun (the launcher
// sets OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK): a plain run, a test and every
// child process behave exactly as without MPI. On one rank nothing changes either.
// PITCHLAB_MPI_STATS=1 makes rank 0 print, at the end, the games each rank played,
// the messages exchanged and the CPU time of rank 0's coordinating thread: all of it,
// and the part spent on work (messages, the in-order sink, the stream) rather than on
// idle looks for messages.
#pragma once

#include <memory>
#include <string>

namespace pitchlab {

class ClusterSession {
 public:
  // Initialises MPI when launched by mpirun/srun on more than one rank; on rank 0 of
  // such a run installs the RemotePlayer. Throws std::runtime_error when MPI fails.
  ClusterSession();
  // Rank 0: tells the other ranks to stop. Every rank: MPI_Finalize.
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;

  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // A rank >= 1: serve jobs until rank 0 says stop. Returns the exit code.
  int Serve();

  struct Impl;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
  std::unique_ptr<Impl> impl_;
};

// For `pitchlab --version`: "MPI: Open MPI v4.1.4 ..." or that the build has no MPI.
std::string ClusterVersionText();

}  // namespace pitchlab
