// Running tallies of one encounter (entrant a against entrant b), fed game by game in
// job order: W/D/L from a's side, the pentanomial counts of the pairs, the goal
// difference per pair and the forfeits of each side. A forfeited game is a loss for the
// team that forfeited whatever the score (experiments/run/game_outcome.h); its goal
// difference is the score as it stood. Constant memory whatever the number of games.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "experiments/run/job.h"
#include "experiments/stats/pentanomial.h"
#include "experiments/stats/trinomial.h"

namespace pitchlab {

// Welford's running mean and variance.
struct RunningMean {
  std::int64_t n = 0;
  double mean = 0.0;
  double m2 = 0.0;
  void Add(double x);
  double SampleSd() const;
};

struct EncounterSummary;

class EncounterTally {
 public:
  // `game` is a game line (experiments/run/stream/game_stream.h) of this encounter.
  void Add(const Job& job, const nlohmann::ordered_json& game);
  const stats::Trinomial& games() const { return games_; }
  const stats::Pentanomial& pairs() const { return pairs_; }
  // Goal difference (a minus b) per game, averaged within each pair.
  const RunningMean& goal_diff() const { return goal_diff_; }
  // a's points so far (wins + draws / 2).
  double points() const { return games_.wins + 0.5 * games_.draws; }
  // Games a (b) forfeited.
  std::int64_t forfeits_a() const { return forfeits_a_; }
  std::int64_t forfeits_b() const { return forfeits_b_; }

 private:
  stats::Trinomial games_;
  stats::Pentanomial pairs_;
  RunningMean goal_diff_;
  std::int64_t forfeits_a_ = 0, forfeits_b_ = 0;
  std::int64_t open_pair_ = -1;  // the pair whose first game has been seen
  double open_points_ = 0.0;
  int open_goal_diff_ = 0;
};

// The statistics of an encounter, as `pitchlab tournament --json` prints them (from
// a's side): games, wins, draws, losses, score and score_ci95, elo and elo_ci95 (from
// the pentanomial model of pairs), goal_diff and goal_diff_ci95 (mean per game, interval
// from the pairs), pentanomial counts [LL, LD+DL, WL+LW+DD, WD+DW, WW], and the
// trinomial Elo, LOS, draw ratio and normalized Elo; "forfeits" {a, b} only when a game
// was forfeited.
nlohmann::ordered_json EncounterJson(const std::string& a, const std::string& b,
                                     const EncounterTally& t);

}  // namespace pitchlab
