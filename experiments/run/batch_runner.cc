#include "experiments/run/batch_runner.h"

#include <tbb/global_control.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <ctime>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "experiments/run/play_game.h"
#include "experiments/run/remote_play.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/slot_pool.h"

namespace pitchlab {
namespace {

struct Played {
  Job job;
  PlayedGame game;
  bool keep = false;     // its replay is written to the replay folder
  bool dropped = false;  // not played: the run had stopped
};

RemoteSlots* remote_slots = nullptr;

// This thread's CPU time (s), for a backend's figures only.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Gives a slot back however its holder leaves.
class Held {
 public:
  Held(SlotPool& pool, bool local_only) : pool_(pool), slot_(pool.Acquire(local_only)) {}
  ~Held() { pool_.Release(slot_); }
  Held(const Held&) = delete;
  Held& operator=(const Held&) = delete;
  const SlotPool::Slot& slot() const { return slot_; }

 private:
  SlotPool& pool_;
  SlotPool::Slot slot_;
};

}  // namespace

RemoteSlots* SetRemoteSlots(RemoteSlots* slots) {
  RemoteSlots* previous = remote_slots;
  remote_slots = slots;
  return previous;
}

bool RecordsInPlay(const Job& job, const BatchOptions& options) {
  return job.return_replay || options.keep_replays.SelectsBeforePlay(job.index) == true;
}

bool KeepsReplay(const Job& job, const BatchOptions& options, const MatchResult& result) {
  // A forfeited game is never selected (experiments/run/replays/replay_selection.h).
  return options.keep_replays.Selects(job.index, FactsOf(result));
}

std::int64_t RunBatch(std::int64_t count, const std::function<Job(std::int64_t)>& job_at,
                      const BatchOptions& options, const PlayedSink& sink) {
  if (!options.keep_replays.SelectsNothing() && options.replay_dir.empty()) {
    throw std::invalid_argument("batch: keep_replays '" + options.keep_replays.text() +
                                "' needs a replay folder (replay_dir is empty)");
  }
  RemoteSlots* const remote = remote_slots;
  const int local =
      options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  std::int64_t next = 0;
  std::int64_t reported = 0;
  std::atomic<bool> stop{false};
  std::atomic<std::int64_t> local_games{0};
  double source_cpu = 0.0, sink_cpu = 0.0;  // each touched by its serial stage only

  // Whatever fails stops the run: the first error is kept and rethrown once the pipeline
  // has drained, and the threads waiting on other ranks are released at once. No stage
  // throws into the pipeline: a cancelled tbb::parallel_pipeline may not destroy the
  // items it holds.
  std::mutex error_mu;
  std::exception_ptr error;
  auto fail = [&] {
    {
      std::lock_guard<std::mutex> lock(error_mu);
      if (!error) error = std::current_exception();
    }
    stop.store(true);
    if (remote != nullptr) remote->Cancel();
  };

  auto run = [&](int remote_count) {
    SlotPool pool(local, remote_count);
    auto source = [&](tbb::flow_control& fc) -> Job {
      const double t0 = remote != nullptr ? ThreadCpuSeconds() : 0.0;
      Job job;
      try {
        if (next >= count || stop.load()) {
          fc.stop();
        } else {
          job = job_at(next++);
        }
      } catch (...) {
        fail();
        fc.stop();
      }
      if (remote != nullptr) source_cpu += ThreadCpuSeconds() - t0;
      return job;
    };
    // Plays `p.job` into `p`; false when it was not played (the run had stopped).
    auto play_into = [&](Played& p) {
      if (stop.load()) return false;
      const bool travels = remote != nullptr && remote->Travels(p.job);
      {
        Held held(pool, !travels);
        if (held.slot().remote) {
          std::optional<PlayedGame> game = remote->Play(held.slot().index, p.job);
          if (!game) return false;
          p.game = std::move(*game);
        } else {
          p.game = PlayGame(p.job, RecordsInPlay(p.job, options));
          ++local_games;
        }
      }
      p.keep = KeepsReplay(p.job, options, p.game.result);
      if (!p.keep && !p.job.return_replay) {
        p.game.replay.reset();
      } else if (!p.game.replay) {
        Held held(pool, /*local_only=*/true);
        p.game.replay = RecordGame(p.job, p.game.result.hash);
      }
      return true;
    };
    auto play = [&](Job job) -> Played {
      Played p{std::move(job), {}, false, true};
      try {
        p.dropped = !play_into(p);
      } catch (...) {
        fail();
        p.dropped = true;
      }
      return p;
    };
    // In job order. A kept replay is written here, not by the worker, so that a run
    // stopped by its sink (an SPRT decided) keeps no replay of a game it did not report.
    auto report = [&](const Played& p) {
      if (stop.load() || p.dropped) return;
      const double t0 = remote != nullptr ? ThreadCpuSeconds() : 0.0;
      try {
        if (p.keep) {
          WriteKeptReplay(*p.game.replay, p.job, p.game.result.hash, options.replay_dir);
        }
        ++reported;
        if (!sink(p.job, p.game)) {
          stop.store(true);
          if (remote != nullptr) remote->Cancel();
        }
      } catch (...) {
        fail();
      }
      if (remote != nullptr) sink_cpu += ThreadCpuSeconds() - t0;
    };

    // Every slot gets a thread: a remote one's waits for its game. TBB is allowed that
    // many threads while this batch runs.
    const int slots = local + remote_count;
    std::optional<tbb::global_control> allow;
    if (slots > static_cast<int>(tbb::global_control::active_value(
                    tbb::global_control::max_allowed_parallelism))) {
      allow.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(slots));
    }
    tbb::task_arena arena(slots);
    arena.execute([&] {
      tbb::parallel_pipeline(
          static_cast<std::size_t>(2 * slots),
          tbb::make_filter<void, Job>(tbb::filter_mode::serial_in_order, source) &
              tbb::make_filter<Job, Played>(tbb::filter_mode::parallel, play) &
              tbb::make_filter<Played, void>(tbb::filter_mode::serial_in_order, report));
    });
  };

  if (remote == nullptr) {
    run(0);
    if (error) std::rethrow_exception(error);
    return reported;
  }
  auto tally = [&] { return BatchTally{local_games.load(), source_cpu + sink_cpu}; };
  try {
    run(remote->Open(options.threads));
  } catch (...) {
    fail();
  }
  try {
    remote->Close(tally());
  } catch (...) {
    fail();  // reported unless an error came first
  }
  if (error) std::rethrow_exception(error);
  return reported;
}

}  // namespace pitchlab
