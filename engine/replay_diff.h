// Tick-by-tick comparison of two recorded matches: the first tick where they differ,
// which field and both values, so a determinism failure points at the moment things
// went apart instead of at a final hash. Used by the engine's determinism tests and by
// re-simulation of replays (experiments/run/replays/replay_check.h).
//
// Compare quantised records (QuantiseTick, or ticks read back from a replay file): that
// is what a replay stores, and a replay read from disk must be comparable with a fresh
// re-simulation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/replay.h"

namespace pitchlab {

struct TickDifference {
  std::size_t index = 0;      // position in the tick vectors
  std::int64_t tick = 0;      // the tick number there (first vector); -1 past its end
  std::string field;          // e.g. "robot_pos[away][3].x", or "tick count"
  std::string first, second;  // the two values, as text that reads back exactly
};

// The first difference between two tick sequences, or nothing when they are equal. A
// sequence that is a prefix of the other differs in "tick count".
std::optional<TickDifference> FirstTickDifference(const std::vector<TickRecord>& a,
                                                  const std::vector<TickRecord>& b);

// "first difference at record 40 (tick 41), field robot_heading[away][3]: 0.1 vs 0.6"
std::string Describe(const TickDifference& difference);

// Every tick quantised as a replay file of `version` stores it (StoredAs: QuantiseTick,
// and the fields an older version lacks at their defaults).
std::vector<TickRecord> Quantised(const std::vector<TickRecord>& ticks,
                                  std::uint32_t version = kReplayVersion);

}  // namespace pitchlab
