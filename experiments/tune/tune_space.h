// The search space of a tuning run, built from the strategy's declared parameter table
// (strategies/core/params.h): one dimension per tuned parameter, with the declared range
// (or a narrower override), the declared scale (linear / log) and integer cells for
// integer (and tunable bool, as 0/1) parameters. Also the fixed values, the start point
// and the strategy definition of a point (typed values, never through spec text).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiments/tune/tune.h"
#include "optimizer/search_space.h"
#include "strategies/core/params.h"
#include "strategies/core/registry.h"

namespace pitchlab {

struct TuneSpace {
  std::string strategy;                 // registry name
  const ParamTable* table = nullptr;    // its declared parameters (defaults.info's)
  StrategyDef defaults;                 // the strategy at its defaults, resolved once
  SearchSpace space;                    // one dimension per tuned parameter
  std::vector<const ParamSpec*> specs;  // the tuned parameters, in space order
  // Fixed values, typed as declared, in the order given.
  std::vector<std::pair<std::string, ParamValue>> fixed;
  std::vector<double> start;  // start point, real units (space order)

  // The typed value of tuned parameter i at `real`: the double itself, the nearest
  // integer for an int, >= 0.5 for a bool.
  ParamValue ValueOf(std::size_t i, double real) const;
  // The fixed and tuned values of a point in real units, in that order.
  std::vector<std::pair<std::string, ParamValue>> Assignments(
      const std::vector<double>& real) const;
  // The strategy with the fixed values and the point's tuned values.
  StrategyDef DefFor(const std::vector<double>& real) const;
  // Its canonical spec, e.g. "principle(k1=0.8,possession_distance=0.1)".
  std::string SpecFor(const std::vector<double>& real) const;
  // The fixed and tuned values (typed as declared) for best.toml.
  ParamValues ValuesFor(const std::vector<double>& real) const;
  std::vector<std::string> Names() const;
};

// Builds the space of `def` (strategy, tune / tune_all, fixed, start). Throws
// std::invalid_argument naming the field ("tune", "fix", "start", "strategy"), the
// parameter, what was wrong and what is allowed, with a "did you mean" for unknown
// names: an unknown strategy or parameter, a parameter that is not tunable, tuned twice
// or both tuned and fixed, bounds outside the declared range or not lo < hi, a start
// value outside the bounds, nothing to tune.
TuneSpace BuildTuneSpace(const TuneDef& def, const std::string& base_dir);

// Command-line forms.
//   ParseTuneList("k1,possession_distance=0.05:0.2")  (name[=lo:hi], comma separated;
//   "all" alone means every tunable parameter: returns an empty list and sets *all)
std::vector<TunedParam> ParseTuneList(const std::string& text, bool* all);
//   ParseAssignments("k1=0.05,swap_margin=0.1", "--start")
std::vector<std::pair<std::string, std::string>> ParseAssignments(const std::string& text,
                                                                  const char* option);
//   ParseOpponents("simurosot_default:2;chaser")  (spec[:weight], ';' separated); an
//   item "@FILE" (a pool file) is returned as it is, weight 1, for the caller to expand
std::vector<TuneOpponent> ParseOpponents(const std::string& text);

}  // namespace pitchlab
