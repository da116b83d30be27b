#include "experiments/run/stream/stream_replay.h"

#include <fmt/format.h>

#include "experiments/run/stream/stream_reader.h"
#include "experiments/run/stream/stream_schedule.h"

namespace pitchlab {
namespace {

// "side 1 of pair 0 of wall vs chaser, seed 2"
std::string GameOf(const Job& job) {
  return fmt::format("side {} of pair {} of {} vs {}, seed {}", job.side, job.pair,
                     job.side == 0 ? job.home_spec() : job.away_spec(),
                     job.side == 0 ? job.away_spec() : job.home_spec(), job.seed);
}

}  // namespace

StreamReplay::StreamReplay(const std::string& path, bool finished)
    : path_(path),
      finished_(finished),
      reader_(std::make_unique<StreamReader>(path, /*to_the_end=*/true)) {}

StreamReplay::~StreamReplay() = default;

nlohmann::ordered_json StreamReplay::Take(const Job& job) {
  if (ended_) throw StreamReplayEnded("the stream's replay has ended already");
  nlohmann::ordered_json game;
  if (!reader_->Next(&game)) {
    ended_ = true;
    const std::string text = fmt::format(
        "{}: the run's schedule goes on past the stream's last game: its loop, fed the "
        "stream's {} games, asks for game {} ({})",
        path_, report_.games, job.index, GameOf(job));
    if (finished_) {
      report_.problems.push_back(text);
    } else {
      report_.notes.push_back(text + ": an unfinished run (no manifest)");
    }
    throw StreamReplayEnded(text);
  }
  const std::int64_t at = game.at("job").get<std::int64_t>();
  if (at != job.index) {  // the stream's reading reports the damaged or missing line
    ended_ = true;
    const std::string text = fmt::format(
        "{}:{}: the run's schedule is followed up to game {} only: the line of game {} "
        "is missing or damaged, and the games after it depend on its result",
        path_, reader_->line(), job.index - 1, job.index);
    report_.notes.push_back(text);
    throw StreamReplayEnded(text);
  }
  if (const std::string d = DescribeDifferenceFromJob(job, game); !d.empty())
    report_.problems.push_back(fmt::format("{}:{}: {}", path_, reader_->line(), d));
  ++report_.games;
  return game;
}

StreamReplayReport StreamReplay::Finish() {
  nlohmann::ordered_json game;
  while (!ended_ && reader_->Next(&game)) {
    report_.problems.push_back(fmt::format(
        "{}:{}: game {} is not in the run's schedule: fed the stream's games, the run's "
        "loop asks for {} games (jobs 0 to {}); a line beyond them belongs to another "
        "run",
        path_, reader_->line(), game.at("job").get<std::int64_t>(), report_.games,
        report_.games - 1));
  }
  ended_ = true;
  return report_;
}

}  // namespace pitchlab
