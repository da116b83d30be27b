// Reduction into one period, [0, period), as `r = fmod(x, period); if (r < 0) r +=
// period` computes it, bit for bit, without calling fmod in the common cases.
//
// Why: fmod was ~6% of a match's instructions (headings wrapped for every view, robot and
// controller each tick), and almost every argument is within two periods of the range.
// fmod's result is exact (x - n * period, no rounding); for |x| < 2 * period it is x, or
// x - period, or x + period, and by Sterbenz's lemma those differences are exact in
// floating point too (period <= |x| <= 2 * period). So the fast paths below return the
// same bits as the fmod form, the sign of a zero included (fmod's result has x's sign).
// Anything else, NaN and infinities included, takes fmod.
#pragma once

#include <cmath>

namespace pitchlab {

inline double ReduceToPeriod(double x, double period) {
  double r;
  if (x >= 0.0 && x < period) {
    r = x;
  } else if (x >= period && x < 2.0 * period) {
    r = x - period;
  } else if (x < 0.0 && x > -period) {
    r = x;
  } else if (x <= -period && x > -2.0 * period) {
    r = std::copysign(x + period, -1.0);  // <= 0, and fmod's -0 when x = -period
  } else {
    r = std::fmod(x, period);
  }
  if (r < 0.0) r += period;
  return r;
}

}  // namespace pitchlab
