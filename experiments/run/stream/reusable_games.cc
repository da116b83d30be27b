#include "experiments/run/stream/reusable_games.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "experiments/run/stream/stream_reader.h"

namespace pitchlab {

ReusableGames::ReusableGames(std::string path) : path_(std::move(path)) {
  StreamReader reader(path_);
  if (!reader.has_header()) {
    throw std::runtime_error(fmt::format(
        "'{}' (the games of a run being extended) has no header line; it was written "
        "whole, so it is damaged: restore it, or delete it and the run's games.jsonl to "
        "start over",
        path_));
  }
  header_ = reader.header();
  nlohmann::ordered_json game;
  while (reader.Next(&game)) {
    Key key{game.at("home").get<std::string>(), game.at("away").get<std::string>(),
            game.at("seed").get<std::uint64_t>()};
    games_.emplace(std::move(key), std::move(game));
  }
  if (!reader.problem().empty()) {
    throw std::runtime_error(
        fmt::format("{} (the games of a run being extended, written whole, so this is "
                    "damage): restore "
                    "the file, or delete it and the run's games.jsonl to start over",
                    reader.problem()));
  }
}

bool ReusableGames::Has(const Job& job) const { return games_.contains(KeyOf(job)); }

std::optional<nlohmann::ordered_json> ReusableGames::Take(const Job& job) {
  const auto it = games_.find(KeyOf(job));
  if (it == games_.end()) return std::nullopt;
  nlohmann::ordered_json game = std::move(it->second);
  games_.erase(it);
  if (game.at("pair") != job.pair || game.at("side") != job.side) {
    // Same teams and seed but another place: the seed contract would be broken.
    throw std::logic_error(
        fmt::format("'{}': the stored game of {} vs {} with seed {} is "
                    "pair {} side {}, the run asks for pair {} side {}",
                    path_, job.home_spec(), job.away_spec(), job.seed,
                    game.at("pair").dump(), game.at("side").dump(), job.pair, job.side));
  }
  game["job"] = job.index;  // keys keep their places: the line is what a fresh run writes
  game["encounter"] = job.encounter;
  return game;
}

void ReusableGames::Forget(const nlohmann::ordered_json& game) {
  games_.erase(Key{game.at("home").get<std::string>(), game.at("away").get<std::string>(),
                   game.at("seed").get<std::uint64_t>()});
}

bool ReusableGames::RemoveFileWhenEmpty() {
  if (!games_.empty() || path_.empty()) return games_.empty();
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  if (ec) {
    throw std::runtime_error(fmt::format("cannot remove '{}': {}", path_, ec.message()));
  }
  return true;
}

}  // namespace pitchlab
