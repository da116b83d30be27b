// What a sweep answers: each point's result against its opponents pooled by their
// weights, and which points are best within the noise.
//
// Pooling. The opponents of a point play separate encounters (own seeds), so their
// means are independent: the pooled value is sum_e w_e m_e with the weights normalised
// to sum 1, and its variance sum_e w_e^2 se_e^2. An encounter's standard error over its
// n pairs: for the goal difference, its Student-t 95% half-width divided by the t
// quantile of n - 1 degrees of freedom; for the score, the sample standard deviation of
// the pair scores (0, 1/4, ..., 1 from the pentanomial counts) over sqrt(n). The pooled
// 95% interval is value +- t se with the Welch-Satterthwaite degrees of freedom
// (var^2 / sum_e (w_e^2 se_e^2)^2 / (n_e - 1)), so one opponent with few pairs is not
// treated as many.
//
// Best points. Within a group of points along one parameter (a 1-D grid; each slice of
// a slices design), the best is the point of the highest pooled value (lowest index on
// ties); a point is "within noise of the best" unless the best exceeds it by more than
// t sqrt(se_best^2 + se_p^2) (a two-sided 95% Welch test of the difference, not
// corrected for multiple comparisons: the set errs towards wide; an exact tie stays in,
// an unbounded se keeps the point in). The values of that set span the interval
// reported for the best value; `contiguous` says whether every point between its ends
// is in it too. A mark is "inside" when the points next to it on either side (or at it)
// are within noise. The resolution of the group is the median over its points of
// t sqrt(2) se: two points that far apart are told apart.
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
  double dof = 0.0;           // Welch-Satterthwaite degrees of freedom (infinite: se 0)
};

// An encounter row's mean and standard error of `key` ("goal_diff" or "score") with its
// degrees of freedom (n - 1 pairs); se infinite with fewer than two pairs. Throws
// std::invalid_argument for another key or a row without it.
struct RowEstimate {
  double mean = 0.0, se = 0.0, dof = 0.0;
};
RowEstimate EstimateOfRow(const nlohmann::ordered_json& row, const std::string& key);

// The pooled `key` of one point's rows (one per opponent, EncounterStats::Json with
// "pairs" and "pentanomial") under `weights` (one per row, > 0).
PooledValue PoolRows(const std::vector<nlohmann::ordered_json>& rows,
                     const std::vector<double>& weights, const std::string& key);

struct BestOfGroup {
  std::string param;        // the parameter the group moves
  std::vector<int> points;  // the group's point indices, in increasing value
  int best = -1;            // point index of the best
  double best_value = 0.0;  // its parameter value
  PooledValue best_result;  // its pooled result
  std::vector<int>
      within_noise;            // point indices within noise of the best (best included)
  double lo = 0.0, hi = 0.0;   // parameter values spanned by within_noise
  bool contiguous = true;      // every group point in [lo, hi] is within noise
  bool on_bound = false;       // the best is the group's smallest or largest value
  double resolution = 0.0;     // median t sqrt(2) se over the group
  std::optional<double> mark;  // the parameter's mark, when it has one
  bool mark_inside = false;    // the points next to the mark are within noise
};

// `pooled[p]` and the parameter value `x[p]` of each point p in `group` (point indices).
BestOfGroup BestInGroup(const std::string& param, const std::vector<int>& group,
                        const std::vector<double>& x,
                        const std::vector<PooledValue>& pooled,
                        std::optional<double> mark);

// {"param", "best": {"value", "point", "result": {"value", "ci95", "se", "dof"}},
//  "within_noise": {"points", "range", "contiguous"}, "on_bound", "resolution", "mark",
//  "mark_inside"}
nlohmann::ordered_json BestJson(const BestOfGroup& b);
nlohmann::ordered_json PooledJson(const PooledValue& v);

}  // namespace pitchlab
