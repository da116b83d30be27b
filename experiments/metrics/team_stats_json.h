// JSON forms of match statistics. Scripts rely on these names; they are stable.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/match_stats.h"

namespace pitchlab {

// One game's statistics of two teams, [0] and [1] (home and away, or entrants a and b).
using GameStats = std::array<TeamStats, 2>;

// One key per statistic of TeamStatFields() (engine/team_stat_fields.h), in its order:
// {"goals", "own_goals", "disallowed_goals", "fouls": {kind: n, ...}, "fouls_total",
//  "stalemates", "possession" (0..1), "passes", "shots", "mode_share": {...},
//  "role_share": {...}}
nlohmann::ordered_json TeamStatsJson(const TeamStats& s);

// The inverse of TeamStatsJson (e.g. for a game line read back from a JSONL stream); a
// foul kind absent from `j` (a stream older than the kind) counts 0. Throws
// std::invalid_argument naming the first missing or mistyped key.
TeamStats TeamStatsFromJson(const nlohmann::json& j);

// What is wrong with `j` as TeamStatsJson output, or "" when nothing is: every key
// present with its type, counts integers in [0, 10^9], fouls_total the sum of the fouls,
// possession and every share in [0, 1]. The message names the key ("'passes' must be
// an integer in [0, 1000000000], got -1"), for callers to prefix with where `j` is.
std::string TeamStatsJsonError(const nlohmann::json& j);

}  // namespace pitchlab
