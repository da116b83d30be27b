// The batch runner: plays jobs on TBB workers and hands every finished game, in job
// order, to the caller (GameRun, game_run.h: the stream and the reductions).
//
// A tbb::parallel_pipeline does it: a serial in-order source of jobs, a parallel stage
// that plays each game (each builds its own Match and teams, nothing shared), and a
// serial in-order sink. At most 2 x threads games are in flight, so memory does not grow
// with the number of games, and the sink sees games in job order whatever the thread
// count or finishing order: every output is byte-identical.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "engine/match.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"
#include "experiments/run/replays/replay_selection.h"

namespace pitchlab {

struct BatchOptions {
  int threads = 0;  // 0 = all cores
  // Games whose replay is kept, in replay_dir (experiments/run/replays/kept_replays.h). A
  // replay is written just before the game reaches the sink, so every game the sink
  // saw has its replay on disk, and no game it did not see has one.
  ReplaySelection keep_replays;
  std::string replay_dir;
};

// Called in job order with each played game. Return false to stop: no later game is
// reported (the decision depends only on the games before it, so a stopped run is as
// reproducible as a full one).
using PlayedSink = std::function<bool(const Job& job, const MatchResult& result)>;

// Plays job_at(0), ..., job_at(count - 1) and returns how many it reported. When a
// RemotePlayer is installed (remote_play.h: an MPI run), it plays them instead, over
// every rank, with the same contract.
std::int64_t RunBatch(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                      const BatchOptions& options, const PlayedSink& sink);

// One job as the play stage plays it: with its replay when `options` selects it (recorded
// in this play when the job alone decides, else played again once its outcome does).
// A forfeited game keeps no replay.
PlayedGame PlayJob(const Job& job, const BatchOptions& options);

}  // namespace pitchlab
