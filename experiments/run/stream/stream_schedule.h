// The schedule a game stream's header defines (`pitchlab verify` checks every game line
// against it): which game each job number is, by the seed contract (job.h). Each kind
// that plays a fixed schedule says how its header reads (Kind::StreamScheduleOf); a
// tuning run, whose candidates depend on its games, has no fixed one: its schedule is
// the one its loop asks for when fed its own recorded games (stream_replay.h).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/run/job.h"

namespace pitchlab {

struct StreamSchedule {
  std::vector<std::string> entrants;  // as the game lines name them
  std::vector<EncounterDef> encounters;
  std::int64_t pairs = 0;
  std::uint64_t seed = 0;
  // The games the run plays: the first `games` jobs (-1: every job of the schedule).
  std::int64_t games = -1;
  // The run may end before its last game (an SPRT that decided): its stream is then a
  // prefix of the schedule.
  bool may_end_early = false;

  // The schedule's jobs (their entrants carry only their specs).
  Schedule Build() const;
  std::int64_t size() const;  // the games the run plays
};

// What a header's "run" (and, for a header that does not name its entrants as the game
// lines do, the first game line, or null) defines; nullopt when it is no header of
// this kind's. Throws std::runtime_error for a header of this kind that does not hold
// a schedule.
using StreamScheduleOf = std::function<std::optional<StreamSchedule>(
    const nlohmann::ordered_json& run, const nlohmann::ordered_json* first_game)>;

// The header fields every fixed schedule has: "entrants" (the specs as the lines name
// them), `pairs_key` and "seed"; the encounters are the kind's to fill in. Throws
// std::runtime_error naming a key that is missing or of the wrong type.
StreamSchedule StreamScheduleBase(const nlohmann::ordered_json& run,
                                  const std::string& pairs_key = "pairs",
                                  bool with_entrants = true);

// "" when `game` (a good line of job `game.job`) is the game `schedule` has at its job
// number, else what differs: "the game is not in the run's schedule (job 18 of 18)",
// "field 'seed' is 1, the schedule's is 2 (the game of pair 0, side 0 of encounter 0)".
std::string ScheduleDifference(const Schedule& schedule, std::int64_t games,
                               const nlohmann::ordered_json& game);

// The first of the fields that say which game a line is (encounter, pair, side, home,
// away, seed) where `game` is not the game `want` asks for, with `want`'s value there;
// nullopt when it is that game. A resume (game_run.h) and verify both compare by it.
struct GameFieldDifference {
  std::string field;
  nlohmann::ordered_json wanted;
};
std::optional<GameFieldDifference> DifferenceFromJob(const Job& want,
                                                     const nlohmann::ordered_json& game);
// The words verify reports it in: "" when `game` is `want`'s game, else "field 'seed'
// is 1, the run's schedule has 2 (game 3 is side 1 of pair 0 of wall vs chaser, seed
// 2): a game of another run or seed".
std::string DescribeDifferenceFromJob(const Job& want,
                                      const nlohmann::ordered_json& game);

}  // namespace pitchlab
