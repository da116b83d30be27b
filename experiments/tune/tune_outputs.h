// The files of a tuning run: the evaluation trace (JSONL and CSV), the convergence plot
// and the JSON number convention they share. Every text is a pure function of its
// inputs (no clock, no paths of the machine), so a resumed run writes the same bytes.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/json_number.h"
#include "experiments/tune/tune_objective.h"

namespace pitchlab {

// One evaluation: a subject's games on one seed set and its objective value.
struct TraceEntry {
  std::int64_t eval = 0;  // 0, 1, 2 ... in the order evaluations happened
  // "search", "reeval" or "validation"; with a hall of fame also "admit" and "drop"
  // (a champion joins or leaves the opponents before `generation`; no games)
  std::string kind;
  std::int64_t generation = 0;  // Ask batch number (validation: -1)
  std::int64_t candidate = -1;  // optimizer's candidate id (-1: not a candidate)
  // "candidate", for validation "best" / "start", for admit / drop "champion"
  std::string subject;
  // "weighted" (all opponents of the generation), or one opponent's (champion's) spec
  std::string against;
  std::vector<double> params;  // tuned parameters, real units (space order)
  ObjectiveEstimate estimate;  // value in the objective's (maximized) sense
  // Hall of fame only: the value against the fixed opponents alone (the yardstick the
  // best is chosen on, tune.h; admit: the champion's pooled one), and an admitted or
  // dropped champion's opponent index (-1: none).
  double pool_value = std::numeric_limits<double>::quiet_NaN();
  std::int64_t opponent_index = -1;
};

// One generation of the search, for the convergence plot.
struct ConvergencePoint {
  std::int64_t generation = 0;
  std::int64_t games = 0;    // games played by the search up to its end
  double batch_best = 0.0;   // best search value of the batch (one sample: optimistic)
  double recommended = 0.0;  // pooled value of the optimizer's Recommendation
  double recommended_lo = 0.0, recommended_hi = 0.0;  // its 95% interval
};

// trace.jsonl: one object per entry, {"eval", "kind", "generation", "candidate",
// "subject", "against", "params": {name: value}, "games", "pairs", "value", "ci95":
// [lo, hi]}; with `hall_of_fame` also "pool_value" and "opponent_index" (null when
// none).
std::string TraceJsonl(const std::vector<TraceEntry>& trace,
                       const std::vector<std::string>& names, bool hall_of_fame = false);
// trace.csv: a header row, then the same fields, one column per parameter; empty cells
// for non-finite numbers (and no opponent index); fields with a comma or a quote are
// quoted.
std::string TraceCsv(const std::vector<TraceEntry>& trace,
                     const std::vector<std::string>& names, bool hall_of_fame = false);
// convergence.svg: the recommendation's value with its 95% band and each batch's best
// search value against games played (experiments/plot/line_chart.h).
std::string ConvergenceSvg(const std::vector<ConvergencePoint>& points,
                           const std::string& strategy, const std::string& objective);

}  // namespace pitchlab
