// Validation of a tuning result on seeds never used in the search
// (ValidationSeedSet(run seed, ...)):
//   - the best point and the start point each play `pairs` side-swapped pairs against
//     every opponent on the SAME validation seeds; per opponent and weighted, their
//     objective values with 95% intervals and the paired difference best - start per
//     pair (goal difference per game for goal_diff, points per game for score and elo)
//     with a Student-t 95% interval: "improved" when its lower end is above zero;
//   - the best head to head against the strategy's own defaults (its plain name):
//     pentanomial score, logistic Elo with 95% interval, LOS and an SPRT
//     (experiments/stats/sprt.h) of H0: elo = elo0 against H1: elo = elo1.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/stats/sprt.h"
#include "experiments/tune/tune_objective.h"
#include "experiments/tune/tune_outputs.h"

namespace pitchlab {

struct ValidationPlan {
  EntrantPtr best, start, defaults;
  std::vector<double> best_params, start_params;  // real units, for the trace
  std::vector<EntrantPtr> opponents;
  std::vector<double> weights;
  // Hall of fame (tune.h): the first `pool` opponents are the fixed ones, the rest the
  // champions, with their opponent indices (`indices`, one per opponent; empty = 0, 1,
  // ...). "weighted" is over the fixed ones; rows say "champion" and
  // "opponent_index". pool = 0: no hall of fame (every opponent fixed, no such fields).
  std::size_t pool = 0;
  std::vector<int> indices;
  TuneObjective objective = TuneObjective::kGoalDiff;
  std::int64_t pairs = 0;  // >= 2 for finite intervals
  std::uint64_t run_seed = 0;
  stats::SprtConfig sprt;
};

// Plays the validation games on `player` (after the search, so job numbers continue)
// and appends one trace entry per evaluation to `trace` (numbered from `trace->size()`).
// Returns validation.json:
//   {"pairs", "objective", "best", "start", "defaults", "against": [{"opponent",
//    "weight", ["champion", "opponent_index",] "best": est, "start": est,
//    "difference": {"mean", "ci95", "improved"}}...], "weighted": {"best", "start",
//    "difference"}, "head_to_head":
//    {"opponent", "pairs", "pentanomial", "score", "score_ci95", "elo", "elo_ci95",
//    "los", "sprt": {...}}}
// where est = {"value", "ci95", "games"}.
nlohmann::ordered_json RunValidation(const ValidationPlan& plan, GamePlayer* player,
                                     std::vector<TraceEntry>* trace);

}  // namespace pitchlab
