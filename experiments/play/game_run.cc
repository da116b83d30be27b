#include "experiments/play/game_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "experiments/play/batch_runner.h"
#include "experiments/play/kept_replays.h"
#include "strategies/scratch_dir.h"

namespace pitchlab {

GameRun::GameRun(const nlohmann::ordered_json& header, GameRunOptions options)
    : options_(std::move(options)) {
  if (options_.replay_dir.empty() && !options_.out_dir.empty()) {
    options_.replay_dir = options_.out_dir + "/replays";
  }
  if (!options_.keep_replays.SelectsNothing() && options_.replay_dir.empty()) {
    throw std::invalid_argument("keep_replays '" + options_.keep_replays.text() +
                                "' needs a folder for the replays (no output folder given)");
  }
  if (options_.out_dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create '" + options_.out_dir + "': " + ec.message());
  }
  stream_ = std::make_unique<GameStream>(options_.out_dir + "/games.jsonl", header);
  // Teams that run foreign code work in folders of their own under OUT/scratch while
  // this run plays (strategies/scratch_dir.h).
  previous_scratch_root_ = SetScratchRoot(options_.out_dir + "/scratch");
  owns_scratch_root_ = true;
}

GameRun::~GameRun() {
  if (!owns_scratch_root_) return;
  SetScratchRoot(previous_scratch_root_);
  std::error_code ec;
  std::filesystem::remove(options_.out_dir + "/scratch", ec);  // only when empty
}

// Feeds the stored games of jobs [first, ...) to the sink; returns the first job index
// not taken from the stream.
std::int64_t GameRun::TakeStored(const Schedule& schedule, std::int64_t first,
                                 std::int64_t last, const GameSink& sink, bool* stopped) {
  MissingReplays missing(options_.keep_replays, options_.replay_dir);
  const bool keep = !options_.keep_replays.SelectsNothing();
  std::int64_t j = first;
  nlohmann::ordered_json game;
  for (; j < last && stream_ != nullptr && stream_->ReadExisting(&game); ++j) {
    Job job = schedule.At(j);
    job.index = next_;
    if (game.value("seed", std::uint64_t{0}) != job.seed ||
        game.value("home", "") != job.home_spec() || game.value("away", "") != job.away_spec()) {
      throw std::runtime_error(fmt::format(
          "'{}': game {} is not the game this run asks for (seed or teams differ); the file "
          "belongs to another run or is damaged: delete it to start over",
          stream_->path(), next_));
    }
    ++next_;
    ++resumed_;
    if (keep) {
      if (options_.keep_replays.Selects(job.index, FactsOf(game))) ++replays_selected_;
      missing.Visit(job, game);
    }
    if (!sink(job, game)) {
      *stopped = true;
      ++j;
      break;
    }
  }
  missing.Write(options_.threads);  // selected games of a resumed run lacking a replay
  return j;
}

bool GameRun::Play(const Schedule& schedule, std::int64_t first, std::int64_t last,
                   const GameSink& sink) {
  if (first < 0 || last > schedule.size() || first > last) {
    throw std::out_of_range(fmt::format("GameRun: jobs [{}, {}) of a schedule of {}", first,
                                        last, schedule.size()));
  }
  bool stopped = false;
  const std::int64_t begin = TakeStored(schedule, first, last, sink, &stopped);
  if (stopped || begin == last) return !stopped;

  const std::int64_t number0 = next_;
  BatchOptions batch{options_.threads, options_.keep_replays, options_.replay_dir};
  RunBatch(
      last - begin,
      [&](std::int64_t k) {
        Job job = schedule.At(begin + k);
        job.index = number0 + k;
        return job;
      },
      batch,
      [&](const Job& job, const MatchResult& result) {
        const nlohmann::ordered_json line = GameJson(job, result);
        if (stream_ != nullptr) stream_->Append(line);
        ++next_;
        ++played_;
        if (options_.keep_replays.Selects(job.index, FactsOf(result))) ++replays_selected_;
        const bool go_on = sink(job, line);
        if (progress_ != nullptr) {
          if (status_) {
            progress_->Done(1, status_);
          } else {
            progress_->Done();
          }
        }
        if (!go_on) stopped = true;
        return go_on;
      });
  return !stopped;
}

GamesPlayed PlaySchedule(const Schedule& schedule, const nlohmann::ordered_json& header,
                         const GameRunOptions& options, bool progress,
                         const std::string& label, const GameSink& sink,
                         const Progress::StatusFn& status) {
  GameRun run(header, options);
  Progress bar(label, schedule.size() - std::min(run.stored(), schedule.size()), progress);
  run.ShowProgress(&bar, status);
  run.Play(schedule, sink);
  bar.Finish(status ? status() : std::string());
  return {run.played(), run.resumed(), run.replays_selected()};
}

}  // namespace pitchlab
