#include "experiments/play/batch_runner.h"

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <optional>
#include <stdexcept>

#include "experiments/play/kept_replays.h"
#include "experiments/play/play_game.h"

namespace pitchlab {
namespace {

struct Played {
  Job job;
  PlayedGame game;
};

// Plays one job, with its replay when selected: recorded in this play when the job
// alone decides it, else played again with recording on once the outcome selects it
// (the other games pay nothing for recording).
Played Play(Job job, const BatchOptions& options) {
  const std::optional<bool> before = options.keep_replays.SelectsBeforePlay(job.index);
  Played p{std::move(job), {}};
  p.game = PlayGame(p.job, before.value_or(false));
  // A forfeited game keeps no replay (experiments/play/replay_selection.h).
  if (p.game.result.forfeit) p.game.replay.reset();
  if (!before.has_value() &&
      options.keep_replays.Selects(p.job.index, FactsOf(p.game.result))) {
    p.game.replay = RecordGame(p.job, p.game.result.hash);
  }
  return p;
}

}  // namespace

std::int64_t RunBatch(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                      const BatchOptions& options, const PlayedSink& sink) {
  if (!options.keep_replays.SelectsNothing() && options.replay_dir.empty()) {
    throw std::invalid_argument("batch: keep_replays '" + options.keep_replays.text() +
                                "' needs a replay folder (replay_dir is empty)");
  }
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
    return Play(std::move(job), options);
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
