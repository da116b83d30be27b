// Plays a scenario file (experiments/scripted/scenario_file.h) under the default match
// conditions: builds both teams (held wheels over the spec's strategy), makes the
// match, starts it from the file's state with a referee that remembers nothing
// (Match::StartFrom), and plays `seconds` of match time, recording the replay.
// Deterministic: the same file gives the same outcome, replay and hash.
#pragma once

#include "engine/match.h"
#include "engine/replay.h"
#include "experiments/scripted/scenario_file.h"

namespace pitchlab {

struct ScenarioOutcome {
  MatchResult result;  // score, statistics, hash, ticks played, forfeit
  Replay replay;       // every tick, with its call
};

// The world a scenario starts from: the file's poses and velocities (robots of a team
// without [[home]]/[[away]] tables keep `base`'s), clock at the start of its half,
// score 0-0. The kick-off placement, when asked for, is the Match's (StartFrom).
WorldState ScenarioStartState(const ScenarioFile& f, const MatchConfig& config,
                              const WorldState& base);

ScenarioOutcome RunScenario(const ScenarioFile& f);

}  // namespace pitchlab
