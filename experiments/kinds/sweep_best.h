// What a sweep answers: each point's result against its opponents pooled by their
// weights, and which points are best within the noise.
//
// Pooling. The opponents of a point play separate encounters (own seeds), so their
// means are independent: the pooled value is sum_e w_e m_e with the weights normalised
// to sum 1, and its standard error sqrt(sum_e w_e^2 se_e^2), where se_e is the
// encounter's standard error (its Student-t 95% half-width over pairs divided by the t
// quantile). The pooled 95% interval is value +- 1.96 se (normal: the pooled degrees of
// freedom are many).
//
// Best points. Within a group of points along one parameter (a 1-D grid; each slice of
// a slices design), the best is the point of the highest pooled value (lowest index on
// ties); a point is "within noise of the best" when the best exceeds it by less than
// 1.96 sqrt(se_best^2 + se_p^2) (a two-sided 95% test of the difference, not corrected
// for multiple comparisons: the set errs towards wide). The parameter values of that set
// span the interval reported for the best value. The resolution of the group is the
// median over its points of 1.96 sqrt(2) se: two points that far apart are told apart.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace pitchlab {

struct PooledValue {
  double value = 0.0;
  double lo = 0.0, hi = 0.0;  // 95% interval (infinite when an encounter has one pair)
  double se = 0.0;            // standard error (infinite as above)
};

// The pooled `key` ("goal_diff" or "score": a row key with a "<key>_ci95" interval) of
// one point's rows (one per opponent, EncounterStats::Json with "pairs") under
// `weights` (one per row, > 0).
PooledValue PoolRows(const std::vector<nlohmann::ordered_json>& rows,
                     const std::vector<double>& weights, const std::string& key);

struct BestOfGroup {
  std::string param;             // the parameter the group moves
  std::vector<int> points;       // the group's point indices, in increasing value
  int best = -1;                 // point index of the best
  double best_value = 0.0;       // its parameter value
  PooledValue best_result;       // its pooled result
  std::vector<int> within_noise; // point indices within noise of the best (best included)
  double lo = 0.0, hi = 0.0;     // parameter values spanned by within_noise
  bool on_bound = false;         // the best is the group's smallest or largest value
  double resolution = 0.0;       // median 1.96 sqrt(2) se over the group
  std::optional<double> mark;    // the parameter's mark, when it has one
  bool mark_inside = false;      // lo <= mark <= hi
};

// `pooled[p]` and the parameter value `x[p]` of each point p in `group` (point indices).
BestOfGroup BestInGroup(const std::string& param, const std::vector<int>& group,
                        const std::vector<double>& x, const std::vector<PooledValue>& pooled,
                        std::optional<double> mark);

// {"param", "best": {"value", "point", "result": {"value", "ci95", "se"}},
//  "within_noise": {"points", "range"}, "on_bound", "resolution", "mark", "mark_inside"}
nlohmann::ordered_json BestJson(const BestOfGroup& b);
nlohmann::ordered_json PooledJson(const PooledValue& v);

}  // namespace pitchlab
