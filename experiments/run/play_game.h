// Plays one job: builds both teams from their definitions (nothing is parsed) and the
// match, and plays it to the end. The only place that makes a Match for a run.
#pragma once

#include <cstdint>
#include <optional>

#include "engine/match.h"
#include "engine/replay.h"
#include "experiments/run/job.h"

namespace pitchlab {

struct PlayedGame {
  MatchResult result;
  std::optional<Replay> replay;  // when recorded
};

PlayedGame PlayGame(const Job& job, bool record_replay = false);

// The replay of `job`, played again with recording on. Throws std::logic_error when its
// match hash is not `expected_hash` (the game is not reproducible: a determinism bug).
Replay RecordGame(const Job& job, std::uint64_t expected_hash);

}  // namespace pitchlab
