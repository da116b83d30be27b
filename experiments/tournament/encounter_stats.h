// Every statistic of one encounter (entrant a against entrant b) with its 95% interval,
// fed game by game in job order: the tournament tally (W/D/L, score, Elo, goal
// difference; experiments/tournament/encounter_tally.h) plus, for each team, the mean
// per game of every metric of experiments/metrics/team_metrics.h. The sample is a
// side-swapped pair (the mean of its two games), so intervals account for the seed the
// pair shares: mean +- t * sd / sqrt(pairs) (stats::SummarizeMean; infinite with one
// pair).
#pragma once

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/run/job.h"
#include "experiments/stats/intervals.h"
#include "experiments/tournament/encounter_tally.h"

namespace pitchlab {

class EncounterStats {
 public:
  // `game` is a game line of this encounter (game_stream.h); the two games of a pair
  // arrive one after the other (the schedule is pair-major, sides adjacent).
  void Add(const Job& job, const nlohmann::ordered_json& game);
  const EncounterTally& tally() const { return tally_; }
  std::int64_t pairs() const { return static_cast<std::int64_t>(pair_count_); }
  // The statistic `name` ("goals", "possession_pct", "mode.attack_pct", ...) of team
  // `side` (0 = a, 1 = b). Throws std::invalid_argument for an unknown name or when no
  // pair is complete.
  stats::MeanSummary Stat(const std::string& name, int side) const;
  // Names of the statistics, in report order (team_metrics.h; modes as first seen).
  const std::vector<std::string>& StatNames(int side) const;
  // EncounterJson(a, b, tally) plus "stats": {"a": {name: {mean, ci95: [lo, hi]}},
  // "b": {...}} (non-finite bounds as null).
  nlohmann::ordered_json Json(const std::string& a, const std::string& b) const;

 private:
  using Values = std::vector<std::pair<std::string, double>>;
  EncounterTally tally_;
  std::size_t pair_count_ = 0;
  std::array<std::map<std::string, std::vector<double>>, 2> samples_;
  std::array<std::vector<std::string>, 2> names_;  // samples_' keys in report order
  std::int64_t open_pair_ = -1;
  std::array<Values, 2> open_;
};

// {"mean", "ci95": [lo, hi]} with non-finite numbers as null.
nlohmann::ordered_json MeanJson(const stats::MeanSummary& m);

}  // namespace pitchlab
