// Where the batch runner can hand its games to other processes. Play knows no MPI: the
// cluster layer (experiments/run/mpi/) installs a RemotePlayer when the program was
// launched by mpirun or srun on more than one rank, and RunBatch (batch_runner.h) then
// runs through it. Without one, RunBatch plays on this process's threads, as always.
#pragma once

#include <cstdint>
#include <functional>

#include "experiments/run/batch_runner.h"

namespace pitchlab {

class RemotePlayer {
 public:
  virtual ~RemotePlayer() = default;
  // RunBatch's contract exactly: plays job_at(0), ..., job_at(count - 1), reports each
  // to `sink` in job order until it returns false, returns how many it reported.
  virtual std::int64_t Run(std::int64_t count,
                           const std::function<Job(std::int64_t)>& job_at,
                           const BatchOptions& options, const PlayedSink& sink) = 0;
};

// Installs `player` (nullptr: none) and returns the previous one. Not thread-safe: set
// once at start-up, before any run.
RemotePlayer* SetRemotePlayer(RemotePlayer* player);

}  // namespace pitchlab
