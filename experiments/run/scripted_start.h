// A scripted start of play (`pitchlab scenario`, experiments/scripted/): a job that
// carries one begins its match from these bodies instead of the kick-off, with a
// referee that remembers nothing from before (Match::StartFrom). Plain data, so a job
// stays a pure description of its game.
#pragma once

#include <array>
#include <optional>

#include "engine/match_config.h"
#include "engine/world_state.h"

namespace pitchlab {

struct ScriptedStart {
  int half = 0;        // 0 or 1: the clock starts in that half...
  double clock = 0.0;  // ...this long after its start (s; to the nearest tick)
  BallState ball;      // (m), (m/s)
  // Each team's five robots (pose and velocity); none: where the match's own kick-off
  // placement put them.
  std::array<std::optional<std::array<BodyState, kRobotsPerTeam>>, kTeams> robots;
  // That team's kick-off placement (the given poses are then ignored); none: in play
  // from the given poses.
  std::optional<int> kickoff_team;
};

// The world `start` begins from over `base`, the match's world before its first tick:
// the clock `clock` into its half, the score 0-0, the given ball and robots.
WorldState StartState(const ScriptedStart& start, const MatchConfig& config,
                      const WorldState& base);

}  // namespace pitchlab
