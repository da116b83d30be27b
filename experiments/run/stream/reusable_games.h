// The games of a run being extended with new entrants, kept until the larger run has
// taken each of them (game_stream.h, "Extending a run").
//
// A run extended with entrants added at the end plays its games in another order than
// the smaller run did (the schedule is pair-major: every pair round now holds the new
// encounters too), so the stored lines are no prefix of the larger run's stream. By the
// seed contract (job.h) each of them is still a game of the larger run, with the same
// teams and seed, and a game's outcome is a pure function of (match config, teams,
// seed): the smaller run's stream is moved to PATH.extending, the stream starts over
// with the larger run's header, and each stored game is written again, under its new job
// and encounter numbers, where the larger run's order reaches it; only the games of the
// new encounters are played. Once every stored game has been taken the side file is
// removed, and the stream is exactly what a fresh run of the larger config writes. A run
// killed in the middle resumes from both files.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>

#include "experiments/run/job.h"

namespace pitchlab {

class ReusableGames {
 public:
  ReusableGames() = default;
  // Reads every game line of the stream `path` (each one checked: stream_reader.h);
  // throws std::runtime_error "FILE:LINE: ..." at the first bad one: the side file is
  // written once, atomically, so a bad line there is damage, never a torn write.
  explicit ReusableGames(std::string path);

  const std::string& path() const { return path_; }
  // The header of the run the games were played in (without its "crc").
  const nlohmann::ordered_json& header() const { return header_; }
  std::int64_t size() const { return static_cast<std::int64_t>(games_.size()); }
  bool Has(const Job& job) const;
  // The stored game `job` asks for (same home and away specs, same seed), renumbered as
  // `job` (its "job" and "encounter"), and forgotten; nullopt when none is stored.
  std::optional<nlohmann::ordered_json> Take(const Job& job);
  // Forgets the stored game with the teams and seed of `game` (a game line), if any: a
  // resumed extension's stream holds it again already.
  void Forget(const nlohmann::ordered_json& game);
  // Removes the side file once every game has been taken (call after the stream that
  // holds them now is synced); false while games remain.
  bool RemoveFileWhenEmpty();

 private:
  using Key = std::tuple<std::string, std::string, std::uint64_t>;  // home, away, seed
  static Key KeyOf(const Job& job) {
    return {job.home_spec(), job.away_spec(), job.seed};
  }

  std::string path_;
  nlohmann::ordered_json header_;
  std::map<Key, nlohmann::ordered_json> games_;
};

}  // namespace pitchlab
