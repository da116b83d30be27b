// The [series] section (series_kind.cc declares its keys).
#pragma once

#include <cstdint>
#include <string>

namespace pitchlab {

struct SeriesSection {
  std::string home, away;  // strategy specs (required)
  // Also summarize the first `prefix_pairs` pairs on their own (0 = no). The schedule
  // is pair-major, so they are exactly the games of a run with pairs = prefix_pairs:
  // one run gives e.g. the paper's 10 games and the several-hundred-pair version.
  std::int64_t prefix_pairs = 0;
  bool compare_paper = false;  // put the paper's Tables 2-4 beside ours in summary.md
  // With compare_paper: the notes explaining the figures outside the paper's range in
  // the fidelity table (experiments/paper/fidelity.h), a path relative to the config's
  // directory; "" = none (every such row then says "not explained yet").
  std::string fidelity_notes;
  // Only the first `games` games of the pairs (0 = all): `pitchlab match --games N`.
  std::int64_t games = 0;
  std::string replay;  // also write the first game's replay here ("" = no)
};

}  // namespace pitchlab
