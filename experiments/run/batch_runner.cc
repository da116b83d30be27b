#include "experiments/run/batch_runner.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <optional>
#include <stdexcept>

#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/play_game.h"
#include "experiments/run/remote_play.h"

namespace pitchlab {
namespace {

struct Played {
  Job job;
  PlayedGame game;
};

RemotePlayer* remote_player = nullptr;

}  // namespace

RemotePlayer* SetRemotePlayer(RemotePlayer* player) {
  RemotePlayer* previous = remote_player;
  remote_player = player;
  return previous;
}

// A job alone may decide that its replay is kept (recorded in this play); else its
// outcome may, and it is played again with recording on (the other games pay nothing
// for recording).
PlayedGame PlayJob(const Job& job, const BatchOptions& options) {
  const std::optional<bool> before = options.keep_replays.SelectsBeforePlay(job.index);
  PlayedGame game = PlayGame(job, before.value_or(false));
  // A forfeited game keeps no replay (experiments/run/replays/replay_selection.h).
  if (game.result.forfeit) game.replay.reset();
  if (!before.has_value() && options.keep_replays.Selects(job.index, FactsOf(game.result))) {
    game.replay = RecordGame(job, game.result.hash);
  }
  return game;
}

std::int64_t RunBatch(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                      const BatchOptions& options, const PlayedSink& sink) {
  if (!options.keep_replays.SelectsNothing() && options.replay_dir.empty()) {
    throw std::invalid_argument("batch: keep_replays '" + options.keep_replays.text() +
                                "' needs a replay folder (replay_dir is empty)");
  }
  if (remote_player != nullptr) return remote_player->Run(count, job_at, options, sink);
  const int threads =
      options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  std::int64_t next = 0;
  std::int64_t reported = 0;
  std::atomic<bool> stop{false};

  auto source = [&](tbb::flow_control& fc) -> Job {
    if (next >= count || stop.load()) {
      fc.stop();
      return {};
    }
    return job_at(next++);
  };
  auto play = [&](Job job) -> Played {
    if (stop.load()) return {std::move(job), {}};
    PlayedGame game = PlayJob(job, options);
    return {std::move(job), std::move(game)};
  };
  // In job order. A kept replay is written here, not by the worker, so that a run
  // stopped by its sink (an SPRT decided) keeps no replay of a game it did not report.
  auto report = [&](const Played& p) {
    if (stop.load()) return;
    if (p.game.replay) {
      WriteKeptReplay(*p.game.replay, p.job, p.game.result.hash, options.replay_dir);
    }
    ++reported;
    if (!sink(p.job, p.game.result)) stop.store(true);
  };

  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_pipeline(
        static_cast<std::size_t>(2 * threads),
        tbb::make_filter<void, Job>(tbb::filter_mode::serial_in_order, source) &
            tbb::make_filter<Job, Played>(tbb::filter_mode::parallel, play) &
            tbb::make_filter<Played, void>(tbb::filter_mode::serial_in_order, report));
  });
  return reported;
}

}  // namespace pitchlab
