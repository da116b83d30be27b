#include "experiments/run/game_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <utility>

#include "base/folder_lock.h"
#include "base/text_file.h"
#include "experiments/run/batch_runner.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/stream/stream_replay.h"
#include "experiments/run/stream/stream_schedule.h"
#include "strategies/foreign/scratch_dir.h"

namespace pitchlab {

GameRun::GameRun(const nlohmann::ordered_json& header, GameRunOptions options)
    : options_(std::move(options)) {
  if (options_.replay != nullptr &&
      (!options_.out_dir.empty() || !options_.keep_replays.SelectsNothing())) {
    throw std::invalid_argument(
        "GameRun: a replay of a recorded stream writes nothing (no output folder, no "
        "kept replays)");
  }
  if (options_.replay_dir.empty() && !options_.out_dir.empty()) {
    options_.replay_dir = options_.out_dir + "/replays";
  }
  if (!options_.keep_replays.SelectsNothing() && options_.replay_dir.empty()) {
    throw std::invalid_argument(
        "keep_replays '" + options_.keep_replays.text() +
        "' needs a folder for the replays (no output folder given)");
  }
  if (options_.out_dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create '" + options_.out_dir + "': " + ec.message());
  }
  lock_ = std::make_unique<FolderLock>(options_.out_dir);  // one run per folder
  // The folder's own replays stay in it: its replays/ must not be a link elsewhere.
  if (options_.replay_dir == options_.out_dir + "/replays") {
    if (std::filesystem::is_symlink(options_.replay_dir, ec)) {
      throw std::runtime_error("'" + options_.replay_dir +
                               "' is a symbolic link; pitchlab keeps an output folder's "
                               "replays inside it (remove the link)");
    }
    RemoveStaleTempFiles(options_.replay_dir);  // ours alone: the folder is locked
  }
  // The stored games of a run extended with entrants get new job numbers: a kept replay
  // (or its viewer page) named by an old one would name another game. Each is recorded
  // again under its new number if still selected.
  const std::string replay_dir = options_.replay_dir;
  auto remove_kept_replays = [replay_dir] {
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(replay_dir, ignored)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("job-") &&
          (name.ends_with(".pitchreplay") || name.ends_with(".pitchreplay.html"))) {
        std::filesystem::remove(entry.path(), ignored);
      }
    }
  };
  stream_ = std::make_unique<GameStream>(options_.out_dir + "/games.jsonl", header,
                                         options_.growable, options_.appendable,
                                         remove_kept_replays);
  if (!stream_->extended().empty()) {
    if (stream_->renumbered()) {
      std::cerr
          << "pitchlab: extending the run in '" << options_.out_dir << "' ("
          << stream_->extended() << "): its " << stream_->reusable()->size()
          << " games are kept (in games.jsonl.extending until each is written again "
             "in the larger run's order) and only the new encounters' games are "
             "played\n";
    } else {
      std::cerr
          << "pitchlab: extending the run in '" << options_.out_dir << "' ("
          << stream_->extended() << "): of its " << stream_->existing_games()
          << " games, those the larger run asks for are kept and only the others are "
             "played\n";
    }
  }
  if (!stream_->recovery().empty()) {
    std::cerr << "pitchlab: warning: " << stream_->recovery() << "\n";
  }
  if (!stream_->from_compressed().empty()) {
    std::cerr << "pitchlab: resuming from '" << stream_->from_compressed()
              << "' (its games written to '" << stream_->path() << "')\n";
  }
  // Teams that run foreign code work in folders of their own under OUT/scratch while
  // this run plays (strategies/foreign/scratch_dir.h). What a killed run's teams left
  // there is nobody's now (this run holds the folder's lock) and goes first; a link
  // named scratch goes itself, never what it points to.
  std::filesystem::remove_all(options_.out_dir + "/scratch", ec);
  if (ec) {
    std::cerr << "pitchlab: warning: cannot remove the scratch folder left in '"
              << options_.out_dir << "/scratch': " << ec.message() << "\n";
  }
  previous_scratch_root_ = SetScratchRoot(options_.out_dir + "/scratch");
  owns_scratch_root_ = true;
}

GameRun::~GameRun() {
  if (!owns_scratch_root_) return;
  SetScratchRoot(previous_scratch_root_);
  std::error_code ec;
  std::filesystem::remove(options_.out_dir + "/scratch", ec);  // only when empty
}

void GameRun::CheckNoGamesBeyond(std::int64_t games_of_run) const {
  if (stream_ == nullptr || stream_->existing_games() <= games_of_run) return;
  throw std::runtime_error(fmt::format(
      "{}:{}: the stream holds {} games, but this run has {}: the lines from here on are "
      "games the run does not ask for (another run's); refusing to resume onto them. "
      "Use another --out folder, or delete the file to start over",
      stream_->path(), games_of_run + 2, stream_->existing_games(), games_of_run));
}

// The stream's lines are checked already (stream_reader.h); this checks that the game
// is the one the schedule asks for here (stream_schedule.h).
std::string GameRun::StoredGameDifference(const Job& job,
                                          const nlohmann::ordered_json& game) const {
  const std::optional<GameFieldDifference> d = DifferenceFromJob(job, game);
  return d ? d->field : "";
}

void GameRun::CheckStoredGame(const Job& job, const nlohmann::ordered_json& game) const {
  if (const std::optional<GameFieldDifference> d = DifferenceFromJob(job, game)) {
    throw std::runtime_error(fmt::format(
        "{}:{}: game {} is not the game this run asks for (field '{}' is {}, this "
        "run's "
        "is {}); the file belongs to another run: use another output folder, or delete "
        "it to start over",
        stream_->path(), job.index + 2, job.index, d->field, game.at(d->field).dump(),
        d->wanted.dump()));
  }
}

// Feeds the stored games of jobs job_at(0), ... to the sink; returns the first job not
// taken from the stream.
std::int64_t GameRun::TakeStored(const std::function<Job(std::int64_t)>& job_at,
                                 std::int64_t count, const GameSink& sink,
                                 bool* stopped) {
  MissingReplays missing(options_.keep_replays, options_.replay_dir);
  const bool keep = !options_.keep_replays.SelectsNothing();
  std::int64_t j = 0;
  nlohmann::ordered_json game;
  for (; j < count && stream_ != nullptr && stream_->ReadExisting(&game); ++j) {
    Job job = job_at(j);
    job.index = next_;
    if (!stream_->extended().empty()) {
      if (const std::string field = StoredGameDifference(job, game); !field.empty()) {
        const std::string kept = stream_->DropFromLastRead();
        std::cerr
            << "pitchlab: the extended run asks for other games than the stored ones "
               "from game "
            << job.index << " on (field '" << field
            << "' differs): those are played again"
            << (kept.empty() ? std::string()
                             : " (the stored lines are kept in '" + kept + "')")
            << "\n";
        break;
      }
    }
    CheckStoredGame(job, game);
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
  return Play(std::vector<Part>{{&schedule, first, last}}, sink);
}

bool GameRun::Play(const std::vector<Part>& parts, const GameSink& sink) {
  // Job i of the list: part `p` holds jobs [starts[p], starts[p + 1]).
  std::vector<std::int64_t> starts{0};
  for (const Part& part : parts) {
    if (part.first < 0 || part.last > part.schedule->size() || part.first > part.last) {
      throw std::out_of_range(fmt::format("GameRun: jobs [{}, {}) of a schedule of {}",
                                          part.first, part.last, part.schedule->size()));
    }
    starts.push_back(starts.back() + part.last - part.first);
  }
  const std::int64_t count = starts.back();
  auto job_at = [&](std::int64_t i) {
    const std::size_t p = static_cast<std::size_t>(
        std::upper_bound(starts.begin(), starts.end(), i) - starts.begin() - 1);
    return parts[p].schedule->At(parts[p].first + i - starts[p]);
  };
  if (options_.replay != nullptr) {  // each job answered by the recorded stream
    for (std::int64_t i = 0; i < count; ++i) {
      Job job = job_at(i);
      job.index = next_;
      const nlohmann::ordered_json game = options_.replay->Take(job);
      ++next_;
      ++resumed_;
      if (!sink(job, game)) return false;
    }
    return true;
  }
  bool stopped = false;
  const std::int64_t begin = TakeStored(job_at, count, sink, &stopped);
  if (stopped || begin == count) {
    // A kill after the stream took the last stored game, before the side file went.
    if (stream_ != nullptr && stream_->reusable() != nullptr) {
      stream_->Sync();  // the lines a killed run appended last are on the disk first
      stream_->reusable()->RemoveFileWhenEmpty();
    }
    return !stopped;
  }
  return PlayRest(job_at, begin, count, sink);
}

bool GameRun::PlayRest(const std::function<Job(std::int64_t)>& job_at, std::int64_t begin,
                       std::int64_t count, const GameSink& sink) {
  ReusableGames* reusable = stream_ != nullptr ? stream_->reusable() : nullptr;
  const std::int64_t number0 = next_;
  auto numbered = [&](std::int64_t i) {  // job i of the list with its stream number
    Job job = job_at(i);
    job.index = number0 + (i - begin);
    return job;
  };
  // The list positions to play: all of them, or those no stored game answers.
  std::vector<std::int64_t> to_play;
  if (reusable != nullptr && reusable->size() > 0) {
    for (std::int64_t i = begin; i < count; ++i) {
      if (!reusable->Has(numbered(i))) to_play.push_back(i);
    }
  }
  const bool all = reusable == nullptr || reusable->size() == 0;
  const std::int64_t n_play =
      all ? count - begin : static_cast<std::int64_t>(to_play.size());
  auto position = [&](std::int64_t k) { return all ? begin + k : to_play[k]; };

  bool stopped = false;
  MissingReplays missing(options_.keep_replays, options_.replay_dir);
  const bool keep = !options_.keep_replays.SelectsNothing();
  std::int64_t cursor = begin;  // the next list position the sink sees
  // Writes the stored games of positions [cursor, end) again, in order.
  auto take_until = [&](std::int64_t end) {
    for (; cursor < end; ++cursor) {
      const Job job = numbered(cursor);
      std::optional<nlohmann::ordered_json> game = reusable->Take(job);
      if (!game) throw std::logic_error("GameRun: a stored game went missing");
      stream_->Append(*game);
      ++next_;
      ++resumed_;
      if (keep) {
        if (options_.keep_replays.Selects(job.index, FactsOf(*game))) ++replays_selected_;
        missing.Visit(job, *game);
      }
      if (!sink(job, *game)) {
        ++cursor;
        stopped = true;
        return false;
      }
    }
    return true;
  };

  BatchOptions batch{options_.threads, options_.keep_replays, options_.replay_dir};
  RunBatch(
      n_play, [&](std::int64_t k) { return numbered(position(k)); }, batch,
      [&](const Job& job, const PlayedGame& game) {
        const MatchResult& result = game.result;
        const std::int64_t pos = begin + (job.index - number0);
        if (!take_until(pos)) {
          // The run stopped at a stored game before this one: its line is never written,
          // so neither is the replay the batch runner kept for it.
          std::error_code ignored;
          std::filesystem::remove(KeptReplayPath(options_.replay_dir, job.index),
                                  ignored);
          return false;
        }
        cursor = pos + 1;
        const nlohmann::ordered_json line = GameJson(job, result);
        if (stream_ != nullptr) stream_->Append(line);
        ++next_;
        ++played_;
        if (options_.keep_replays.Selects(job.index, FactsOf(result)))
          ++replays_selected_;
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
  if (!stopped && !all) take_until(count);
  if (stream_ != nullptr) stream_->Sync();
  missing.Write(options_.threads);  // the selected stored games, under their new numbers
  if (reusable != nullptr)
    reusable->RemoveFileWhenEmpty();  // after the Sync: all in stream
  return !stopped;
}

GamesPlayed PlaySchedule(const Schedule& schedule, const nlohmann::ordered_json& header,
                         const GameRunOptions& options, bool progress,
                         const std::string& label, const GameSink& sink,
                         const Progress::StatusFn& status) {
  GameRun run(header, options);
  run.CheckNoGamesBeyond(schedule.size());  // before any game
  Progress bar(label, schedule.size() - std::min(run.stored(), schedule.size()),
               progress);
  run.ShowProgress(&bar, status);
  run.Play(schedule, sink);
  run.CheckNoGamesBeyond(run.games());  // a run that stopped early (an SPRT decided)
  bar.Finish(status ? status() : std::string());
  return {run.played(), run.resumed(), run.replays_selected()};
}

}  // namespace pitchlab
