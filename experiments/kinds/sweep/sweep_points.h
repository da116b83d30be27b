// The points of a sweep: a 1-D or 2-D grid, or a Latin hypercube, over parameters of
// one strategy and match conditions ("match.KEY"), each point a definition of that
// strategy with the point's strategy values set (typed, never through spec text) and,
// when it sets match conditions, its own match config.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/match_config.h"
#include "experiments/kinds/sweep/sweep_section.h"
#include "experiments/run/job.h"
#include "strategies/core/registry.h"

namespace pitchlab {

struct SweepPoint {
  std::vector<double> values;  // one per swept parameter, in the config's order
  EntrantPtr entrant;          // the base strategy with its parameters' values set
  // The run's match config with the point's match conditions set; null when the sweep
  // sets none (the point plays under the run's).
  std::shared_ptr<const MatchConfig> match;
  // A slices design: the index of the one parameter this point moves (the others keep
  // the base strategy's values); -1 for a grid or a Latin hypercube.
  int slice = -1;
};

// The values of one grid parameter: its explicit values, or min + k * step for every
// k with min + k * step <= max (+1e-9 * step, so a step that divides the range ends on
// max despite rounding), or `count` values evenly spaced from min to max. Doubles are
// rounded to 12 significant digits (0.15, not 0.15000000000000002), integers to the
// nearest integer (duplicates removed).
std::vector<double> GridValues(const SweepParam& p);

// Every combination of the parameters' grid values; the first parameter varies slowest
// (point index = i0 * n1 + i1 for two parameters).
std::vector<std::vector<double>> GridPoints(const std::vector<SweepParam>& params);

// A Latin hypercube of `samples` points in the parameters' [min, max] box: along each
// parameter the range is cut into `samples` equal strata and every stratum holds
// exactly one point, at a uniform position inside it; strata are matched across
// parameters by independent random permutations. A pure function of `seed`
// (pitchlab::Rng). Integer parameters are rounded afterwards (strata narrower than 1
// may then share a value).
std::vector<std::vector<double>> LatinHypercube(const std::vector<SweepParam>& params,
                                                int samples, std::uint64_t seed);

// `base` with each strategy parameter set to its value (an integer parameter as an
// integer), named by its canonical spec; match conditions are left out.
StrategyDef PointDef(const StrategyDef& base, const std::vector<SweepParam>& params,
                     const std::vector<double>& values);

// `base` with each match condition ("match.KEY") set to its value; strategy parameters
// are left out. Throws std::invalid_argument for a value out of its range.
MatchConfig PointMatch(const MatchConfig& base, const std::vector<SweepParam>& params,
                       const std::vector<double>& values);

// The base strategy's value of every swept (strategy) parameter, in the config's order.
std::vector<double> BaseValues(const std::vector<SweepParam>& params,
                               const StrategyDef& base);

// A slices design: for each parameter in turn, its grid values with every other
// parameter at `base_values` (so a value equal to the base appears once per slice).
// Returns (slice index, values) per point.
std::vector<std::pair<int, std::vector<double>>> SlicePoints(
    const std::vector<SweepParam>& params, const std::vector<double>& base_values);

// The points of `sweep` on `base` (the resolved sweep.strategy) and `match` (the run's
// match config): the grid, the Latin hypercube drawn from `seed`, or the slices (each
// point's spec sets only its slice's parameter).
std::vector<SweepPoint> SweepPoints(const SweepSection& sweep, const StrategyDef& base,
                                    const MatchConfig& match, std::uint64_t seed);

}  // namespace pitchlab
