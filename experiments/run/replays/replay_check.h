// Checking a replay by playing it again: a replay's header holds everything that
// defines its match (the match config as config_json, both teams as canonical strategy
// specs, the seed), so the match can be rebuilt from the header alone and compared
// with the replay tick by tick (engine/replay_diff.h).
#pragma once

#include <optional>
#include <string>

#include "engine/replay.h"

namespace pitchlab {

// Plays the match `replay` records again, with recording on: the config from
// MatchConfigFromJson(header.config_json), the teams from MakeStrategy(header home and
// away names), the header's seed. Throws std::invalid_argument when the header's config
// or a team cannot be rebuilt (naming which) or when its decision_hz / half_duration
// disagree with its config_json.
Replay Resimulate(const Replay& replay);

// The first difference between two replays of a match, comparing their quantised ticks
// (so a fresh recording compares with one read from a file) in the fields the older of
// the two versions holds (StoredAs, engine/replay.h), then the tick count and the match
// hash: "tick 301, robot_pos[home][2].x: 0.5194 vs 0.5198"; nothing when
// they are the same.
std::optional<std::string> FirstDifference(const Replay& a, const Replay& b);

}  // namespace pitchlab
