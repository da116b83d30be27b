// The team interface: what a team sees each decision and what it returns. The engine
// calls it; strategies implement it. The engine knows nothing of any strategy.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/field_geometry.h"
#include "engine/world_state.h"

namespace pitchlab {

// Whose restart it is, from the viewing team's side.
enum class RestartOwner : std::uint8_t { kAnyone = 0, kUs = 1, kThem = 2 };

// A read-only view from one team's side. Coordinates are turned (rotated by 180 degrees
// about the field centre when needed) so that every team attacks towards +x: its own
// goal is at x = -length/2, the opponents' goal at +length/2. Rotation, not mirroring,
// keeps left and right wheels where they are. With camera noise or latency configured,
// poses are the noisy, delayed ones; velocities are those of the delayed state.
struct TeamView {
  std::int64_t tick = 0;     // decision index since kick-off of the match
  double time = 0.0;         // match clock (s)
  double half_duration = 0;  // (s)
  int half = 0;              // 0 or 1
  double dt = 1.0 / 60.0;    // time between decisions (s)
  GameState game_state = GameState::kPlaceKick;
  RestartOwner restart_owner = RestartOwner::kAnyone;
  int our_score = 0;
  int their_score = 0;
  std::array<BodyState, kRobotsPerTeam> us{};    // ours; index 0 is the goalkeeper
  std::array<BodyState, kRobotsPerTeam> them{};  // the opponents'
  BallState ball;
  const FieldGeometry* field = nullptr;  // never null during a match
  double robot_size = 0.075;             // (m)
  double ball_radius = 0.02135;          // (m)
  double max_wheel_speed = 2.9;          // (m/s)
  double wheel_track = 0.083;            // (m)
};

// Wheel speeds for one robot (m/s, positive drives forward). The engine clamps them to
// the robot's limits and replaces non-finite values by zero.
struct WheelCommand {
  double left = 0.0;
  double right = 0.0;
};

inline constexpr std::uint8_t kNoLabel = 0xFF;

// One decision: a command per robot, plus optional labels (indices into the team's
// LabelSet) that the engine records in replays and in the statistics.
struct TeamCommand {
  std::array<WheelCommand, kRobotsPerTeam> wheels{};
  std::uint8_t mode = kNoLabel;  // e.g. the paper's tactic (defense/attack)
  std::array<std::uint8_t, kRobotsPerTeam> roles{kNoLabel, kNoLabel, kNoLabel, kNoLabel,
                                                 kNoLabel};
};

// The names behind a team's label indices.
struct LabelSet {
  std::vector<std::string> modes;
  std::vector<std::string> roles;
};

// Thrown by a team (from Reset or Decide) that cannot go on: a strategy library that
// crashed, exited, hung past its time limit, could not be loaded or returned commands
// that are no numbers. The match ends at that tick as a forfeit of that team
// (engine/match.h, MatchResult::forfeit); what() is the reason, recorded as it is, so
// it should name what failed and how, in words that do not change from run to run.
// Any other exception from a team is a bug and ends the program's run.
class TeamFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Team {
 public:
  virtual ~Team() = default;
  // Called once before the match (and again to replay it) with the match's seed, so a
  // randomised team is reproducible. May throw TeamFailure.
  virtual void Reset(std::uint64_t seed) = 0;
  // Called every decision tick. May throw TeamFailure.
  virtual TeamCommand Decide(const TeamView& view) = 0;
  // Names of the labels this team reports; empty when it reports none.
  virtual LabelSet Labels() const { return {}; }
  // A short human-readable name (for tables and replays).
  virtual std::string Name() const = 0;
};

}  // namespace pitchlab
