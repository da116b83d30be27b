// Other processes as executor slots of the batch runner. Play knows no MPI: the cluster
// layer (experiments/run/mpi/) installs a RemoteSlots when the program was launched by
// mpirun or srun on more than one rank, and RunBatch (batch_runner.h) then plays on its
// slots beside the local threads. The runner stays the only scheduler -- its pipeline
// picks the jobs, bounds them, stops and reports in order -- and a remote slot only
// plays the job it is given: the job goes over, the calling thread waits for its game.
// Without one, RunBatch plays on this process's threads alone.
#pragma once

#include <cstdint>
#include <optional>

#include "experiments/run/job.h"
#include "experiments/run/play_game.h"

namespace pitchlab {

// What this process did in a batch, for a backend's figures (PITCHLAB_MPI_STATS).
struct BatchTally {
  std::int64_t local_games = 0;  // played on this process's threads
  // CPU time of the pipeline's serial stages (the jobs' source, the in-order sink with
  // the stream and the reductions), on whichever threads ran them (s).
  double serial_cpu_seconds = 0.0;
};

// One batch at a time: Open, then Play from any number of threads, Cancel at most once,
// then Close.
class RemoteSlots {
 public:
  virtual ~RemoteSlots() = default;
  // Starts a batch whose --threads is `threads` (0 = each process's cores) and returns
  // how many jobs the other processes take at once: the remote slots 0 .. n - 1.
  virtual int Open(int threads) = 0;
  // Whether `job` can be played elsewhere: it must be rebuilt there from what it says
  // (a scripted start or a definition made in code, as a scenario's teams, cannot).
  virtual bool Travels(const Job& job) const = 0;
  // Plays `job` on remote slot `slot` (one job per slot at a time) and returns its game
  // without a replay; blocks the calling thread until it is in. nullopt once the batch
  // is cancelled. Throws std::runtime_error when it failed there (naming the rank).
  virtual std::optional<PlayedGame> Play(int slot, const Job& job) = 0;
  // The run stopped (its sink said so, or a game failed): every Play returns nullopt
  // and the other processes drop the jobs they still hold. Any thread; returns at once.
  virtual void Cancel() = 0;
  // Ends the batch once every Play has returned.
  virtual void Close(const BatchTally& tally) = 0;
};

// Installs `slots` (nullptr: none) and returns the previous one. Not thread-safe: set
// once at start-up, before any run.
RemoteSlots* SetRemoteSlots(RemoteSlots* slots);

}  // namespace pitchlab
