// Mean of a list of measurements with a 95% Student-t interval: used for the mean goal
// difference per pair (or per game), and for any other per-sample quantity.
//
// The interval is mean +- t_{0.975, n-1} * s / sqrt(n), with s the sample standard
// deviation (n - 1 in the denominator) and t the exact Student quantile
// (distributions.h), for every n >= 2: no switch to the normal quantile at some n, so
// there is no jump in the interval (t_{0.975, 29} = 2.045 vs z = 1.960). With n = 1 the
// spread is unknown and the interval is (-inf, +inf). With n >= 2 values all equal the
// interval is [mean, mean]: the values' range is not known here, so no sound interval
// can be made from them; reports print such an interval as the value and "(every
// sample alike: no spread to estimate)" (base/interval_text.h), never as "[x, x]". A
// score, whose range [0, 1] is known, gets an exact interval instead (elo.h).
#pragma once

#include <cstdint>
#include <span>

#include "experiments/stats/elo.h"

namespace pitchlab::stats {

struct MeanSummary {
  std::int64_t n = 0;
  double mean = 0;
  double stddev = 0;          // sample standard deviation (n - 1); 0 when n = 1
  double standard_error = 0;  // stddev / sqrt(n); +inf when n = 1
  Interval ci95;              // mean +- t * standard_error
};

// Throws std::invalid_argument if `values` is empty or holds a non-finite value; `what`
// names the quantity in the message (e.g. "goal_diff").
MeanSummary SummarizeMean(std::span<const double> values, const char* what = "values");

}  // namespace pitchlab::stats
