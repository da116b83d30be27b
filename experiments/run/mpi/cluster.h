// A run's games over MPI ranks: `mpirun -np N pitchlab <command> ...` (or srun).
//
// Rank 0 runs the command exactly as a single process does -- it parses the config,
// owns the game stream (the checkpoint), the progress line and every output -- and its
// batch runner (experiments/run/batch_runner.h) stays the only scheduler: the other
// ranks are executor slots of its pipeline beside rank 0's own threads
// (experiments/run/mpi/rank_slots.h). Each job goes over as everything needed to play
// it (experiments/run/mpi/wire.h), so ranks >= 1 never parse the command; they are job
// servers (experiments/run/mpi/job_server.h) until rank 0 is done. Games come back bit
// for bit and reach the run's sink in job order, so every output is byte-identical to a
// single-process run of the same config and seed, whatever the number of ranks and
// threads, and a killed run resumes from its stream with any number of ranks. A job
// that cannot be rebuilt from text (a scenario's) is played on rank 0.
//
// MPI is initialised only when the program was launched by mpirun or srun (the launcher
// sets OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK): a plain run, a test and every
// child process behave exactly as without MPI. On one rank nothing changes either.
// PITCHLAB_MPI_STATS=1 makes rank 0 print, at the end, the games each rank played,
// the messages exchanged and the CPU time rank 0 spent coordinating (its link thread,
// the in-order sink, the stream): all of it, and the part spent on work rather than on
// idle looks for messages.
#pragma once

#include <memory>
#include <string>

namespace pitchlab {

class ClusterSession {
 public:
  // Initialises MPI when launched by mpirun/srun on more than one rank; on rank 0 of
  // such a run installs the other ranks as the batch runner's remote slots. Throws
  // std::runtime_error when MPI fails.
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
