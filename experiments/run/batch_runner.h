// The batch runner: plays jobs and hands every finished game, in job order, to the
// caller (GameRun, game_run.h: the stream and the reductions). The only scheduler of
// games, whether they are played on this process's threads or also on other MPI ranks.
//
// A tbb::parallel_pipeline does it: a serial in-order source of jobs, a parallel stage
// that plays each game on an executor slot (slot_pool.h) -- a local one plays it on its
// thread (each game builds its own Match and teams, nothing shared), a remote one hands
// it to another process and waits for the game (remote_play.h) -- and a serial in-order
// sink. At most 2 x slots games are in flight, so memory does not grow with the number
// of games, and the sink sees games in job order whatever the slot, thread or rank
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
  int threads = 0;  // local slots (and each MPI rank's threads); 0 = all cores
  // Games whose replay is kept, in replay_dir (experiments/run/replays/kept_replays.h). A
  // replay is written just before the game reaches the sink, so every game the sink
  // saw has its replay on disk, and no game it did not see has one.
  ReplaySelection keep_replays;
  std::string replay_dir;
};

// Called in job order with each played game (its replay only when the job asked for it:
// Job::return_replay). Return false to stop: no later game is reported (the decision
// depends only on the games before it, so a stopped run is as reproducible as a full
// one).
using PlayedSink = std::function<bool(const Job& job, const PlayedGame& game)>;

// Plays job_at(0), ..., job_at(count - 1) and returns how many it reported. When
// RemoteSlots are installed (remote_play.h: an MPI run), the other ranks play jobs too,
// with the same contract.
std::int64_t RunBatch(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                      const BatchOptions& options, const PlayedSink& sink);

// The replay decision, the same wherever a job is played. A job alone may decide that
// its game is recorded: it asks for its replay, or the selection keeps its replay
// whatever its outcome; then a local slot records it in the play itself.
bool RecordsInPlay(const Job& job, const BatchOptions& options);
// Whether the replay of `job`'s game, once played, is kept in replay_dir (a forfeited
// game keeps none). A game that needs its replay and came without one (its outcome
// decided, or another rank played it) is played again with recording on.
bool KeepsReplay(const Job& job, const BatchOptions& options, const MatchResult& result);

}  // namespace pitchlab
