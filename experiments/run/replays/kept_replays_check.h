// Checking a run's kept replays (kept_replays.h) against its game stream: each
// DIR/job-N.pitchreplay must read cleanly (its CRC-32 and structure, engine/replay.h)
// and carry the match hash of game N's line, so a replay shown for a game is that game.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pitchlab {

struct KeptReplaysReport {
  std::int64_t checked = 0;           // replay files read
  std::vector<std::string> problems;  // "FILE: what is wrong", in file-name order
};

// Checks every job-N.pitchreplay in `dir` (nothing when `dir` does not exist);
// `hashes[N]` is game N's "hash" from the stream (16 hex digits; "" when the stream has
// no good line of game N). Other files in the folder are ignored.
KeptReplaysReport CheckKeptReplays(const std::string& dir,
                                   const std::vector<std::string>& hashes);

}  // namespace pitchlab
