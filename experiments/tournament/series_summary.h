// Mean and spread of every per-team statistic over a series of games between two
// entrants a and b (whichever was at home), for the match table and the "summary"
// object of `pitchlab match --json`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/metrics/team_stats_json.h"

namespace pitchlab {

struct StatSummary {
  std::string name;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation over games (0 for one game)
};

struct SeriesSummary {
  int games = 0;
  int a_wins = 0, draws = 0, b_wins = 0;
  double goal_diff_mean = 0.0;  // a minus b, per game
  double goal_diff_sd = 0.0;
  std::vector<StatSummary> a, b;  // same names, same order
};

// games[g][0] is a's statistics in game g, [1] b's.
SeriesSummary Summarize(const std::vector<GameStats>& games);
nlohmann::ordered_json SummaryJson(const SeriesSummary& s);

}  // namespace pitchlab

namespace pitchlab {
// A text table: one row per statistic, "mean ± sd" per team.
std::string SeriesTable(const SeriesSummary& s, const std::string& a_label,
                        const std::string& b_label);
}  // namespace pitchlab
