// How a report prints a 95% interval of zero width, [x, x] with x finite: the mean of
// samples that are all alike (experiments/stats/intervals.h). Reports print the value
// and kNoSpreadText in its place, never "[x, x]", which would read as certainty.
#pragma once

#include <cmath>

namespace pitchlab {

inline constexpr const char* kNoSpreadText =
    "(every sample alike: no spread to estimate)";

inline bool IsZeroWidth(double lo, double hi) { return std::isfinite(lo) && lo == hi; }

}  // namespace pitchlab
