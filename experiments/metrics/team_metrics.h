// The per-team metrics of a game, declared once: the key that every summary, JSON, CSV
// and report uses, its label, unit and definition, and the paper's figure where the
// paper gives one (strategies/principle/README.md, Tables 2-4: per game, averages over
// its 10 five-minute games of its team, "home", against the simulator's default team).
// Every count statistic of engine/team_stat_fields.h is a per-game metric with the key,
// label, unit and definition of its row, in that table's order; beside them are the
// metrics derived from the statistics (wins_pct, fouls.<kind>, fouls_and_stalemates,
// possession_pct, the tactic shares). The statistics are defined in
// engine/match_stats.h. Three of them have several definitions, chosen per match by
// value (StatsConfig, engine/stats_config.h: the match conditions stats.possession,
// stats.passes, stats.stalemates): a metric's definition text names the default one;
// MetricDefinition(metric, config) the one a run used, and StatsDefinitionsJson(config)
// records the choice in summaries.
//
// Keys, in report order (the counts in their table's order, each followed by what is
// derived from it):
//   wins_pct, goals, own_goals, disallowed_goals, fouls_total, fouls.<kind> (one per
//   FoulKind, engine/referee/call.h), stalemates, fouls_and_stalemates, possession_pct,
//   passes, shots, then mode.<name>_pct for every mode the team reports (the paper's
//   tactics "defense" and "attack" are declared; any other mode gets a generic entry).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/match_stats.h"
#include "engine/team_stat_fields.h"

namespace pitchlab {

struct TeamMetric {
  std::string key;
  std::string label;       // for tables, e.g. "goals scored"
  std::string unit;        // "per game" or "% of the game"
  std::string definition;  // how it is measured, in one sentence
  // The paper's per-game figure for its team and for the default team (none where the
  // paper gives none).
  std::optional<double> paper_home, paper_away;
  std::string mode;   // a tactic share: the mode's name ("" otherwise)
  int foul_kind = 0;  // fouls of one kind: its FoulKind (0 otherwise)
  // A statistic's value (a count, or a share as a percentage): its row, else null.
  const TeamStatField* stat = nullptr;
  // Its value in one game for the team with statistics `own` (the opponent's `other`).
  double (*value)(const TeamMetric& self, const TeamStats& own, const TeamStats& other);
  // The paper's per-game values behind paper_home / paper_away (its games 1..10,
  // Tables 2-4), empty where the paper gives none.
  std::vector<double> paper_home_games, paper_away_games;

  double Of(const TeamStats& own, const TeamStats& other) const {
    return value(*this, own, other);
  }
};

// The definition of `metric` under `config`: its own text, with the chosen rule's
// definition for possession_pct, passes, stalemates and fouls_and_stalemates.
std::string MetricDefinition(const TeamMetric& metric, const StatsConfig& config);

// {"possession": {"rule": "control", "definition": "..."}, "passes": ...,
// "stalemates": ...}: which definitions a run's statistics used.
nlohmann::ordered_json StatsDefinitionsJson(const StatsConfig& config);
// One Markdown paragraph saying the same.
std::string StatsDefinitionsMarkdown(const StatsConfig& config);

// Every declared metric, in report order (the two declared tactic shares last).
const std::vector<TeamMetric>& TeamMetrics();

// The metric `key`: a declared one, or for "mode.<name>_pct" of an undeclared mode a
// generic tactic-share metric; none for an unknown key.
std::optional<TeamMetric> FindTeamMetric(std::string_view key);

// The key of the share of `mode`: "mode.<mode>_pct".
std::string ModeMetricKey(const std::string& mode);

// Every metric of a team in one game, in report order: the declared non-mode metrics,
// then the share of every mode the team reports (by name; unlabelled ticks are not a
// mode).
std::vector<std::pair<std::string, double>> TeamMetricValues(const TeamStats& own,
                                                             const TeamStats& other);

}  // namespace pitchlab
