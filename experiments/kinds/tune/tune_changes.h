// The "What changed" table of a tuning run's summary.md: per tuned parameter the start,
// the best, the change, the range searched, where in it the best lies ("at") and
// whether it lies on a bound.
//
// "at" is measured in the search's own coordinates, the ones the optimizer moves in
// (optimizer/search_space.h): linear dimensions linearly, log-scale ones in log space
// (position_gain over [0.5, 20] at 3.16 is at 50%, not 7%); integers by their value
// (lo at 0%, hi at 100%). "On a bound" = within 2% of the searched range from an end, in
// those coordinates: the optimum may lie beyond the range, and a step of the search is
// that size, so widening the range there is worth a try.
//
// A sweep's rule differs (experiments/kinds/sweep/sweep_best.h): its best is "on a bound"
// when it is the grid's first or last value, since a grid has only its points and nothing
// between them; a continuous search can end anywhere, so it needs a margin instead.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pitchlab {

// Where `v` lies in the dimension `dim` (an item of summary.json's run.tune: name, lo,
// hi, scale "linear" or "log", integer, start): 0 at lo, 1 at hi, in the search's
// coordinates; 0 when the range is empty.
double TuneRangePosition(const nlohmann::ordered_json& dim, double v);

// The table (with its heading line) for the best values `best` of a run whose
// summary.json part is `summary` (its run.tune gives the ranges). A parameter missing
// from run.tune gets its best value alone.
std::string TuneChangeMarkdown(const std::vector<std::pair<std::string, double>>& best,
                               const nlohmann::ordered_json& summary);

}  // namespace pitchlab
