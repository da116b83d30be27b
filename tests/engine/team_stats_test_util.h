// Statistics of one team with every statistic of TeamStatFields()
// (engine/team_stat_fields.h) non-zero and each count different, filled through the
// table, so that a test of everything the table drives also covers a statistic added
// later.
#pragma once

#include <cmath>
#include <string>

#include "engine/team_stat_fields.h"

namespace pitchlab::testing {

// `seed` (>= 1) makes the values of two teams differ. Every count is seed * 100 + its
// row (fouls: + 10 * kind), so a value read into the wrong member shows; shares are
// values that decimal text could round (just above 0.3).
inline TeamStats EveryStatNonZero(int seed = 1) {
  TeamStats s;
  int row = 0;
  for (const TeamStatField& f : TeamStatFields()) {
    ++row;
    const int base = seed * 100 + row;
    switch (f.type) {
      case TeamStatType::kCount:
        s.*f.count = base;
        break;
      case TeamStatType::kShare:
        s.*f.share = std::nextafter(0.3 + 0.01 * row, 1.0);
        break;
      case TeamStatType::kFoulCounts:
        // Index 0 (kNone) is no foul: it stays 0, as a StatsRecorder leaves it.
        for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
          (s.*f.fouls)[k] = base + 10 * k;
        }
        break;
      case TeamStatType::kFoulTotal:
        break;  // derived
      case TeamStatType::kLabelShares:
        s.*f.shares = {{"", std::nextafter(0.25, 1.0)},
                       {std::string(f.key) + "_label", 0.5 + 0.01 * row}};
        break;
    }
  }
  return s;
}

}  // namespace pitchlab::testing
