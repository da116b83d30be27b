// Everything that defines a match, with units and defaults. Same config + same seed +
// same teams => the same match, bit for bit. Every field is declared once more, with its
// key, unit, range and help, in the table of engine/match_config_fields.h, from which
// validation, JSON, config files and flags derive: a new field needs an entry there
// (tests/engine/match_config_fields_test.cc fails until it has one).
#pragma once

#include <cstdint>
#include <string>

#include "engine/body_params.h"
#include "engine/field_geometry.h"
#include "engine/physics_preset.h"
#include "engine/referee/referee_config.h"
#include "engine/stats_config.h"

namespace pitchlab {

// Camera model applied to the views teams get (off by default).
struct CameraConfig {
  double position_noise = 0.0;  // std. dev. of Gaussian noise on x and y (m)
  double heading_noise = 0.0;   // std. dev. of Gaussian noise on headings (rad)
  int latency_ticks = 0;        // the view shows the state this many decisions ago

  friend bool operator==(const CameraConfig&, const CameraConfig&) = default;
};

struct MatchConfig {
  FieldGeometry field = FieldPreset("mirosot");
  RobotParams robot;
  BallParams ball;
  RefereeConfig referee;
  CameraConfig camera;
  // How the statistics are measured (not the play: a match's outcome and hash do not
  // depend on it).
  StatsConfig stats;
  double decision_hz = 60.0;  // team decisions per second
  int substeps = 1;           // physics sub-steps per decision (at least 1)
  // Extra sub-steps are added on a tick where some pair of bodies could close by more
  // than this distance within one sub-step (m), so the ball never tunnels through a
  // robot, a wall or a post (Box2D's own continuous collision is off; see
  // engine/physics_world.h).
  double max_closing_per_substep = 0.008;
  // The same for two robots (m). Two 7.5 cm squares can only pass through each other by
  // closing more than a robot's width (75 mm) in one sub-step, and Box2D separates an
  // overlap of a centimetre or two within a step or two; the ball's 8 mm limit, applied
  // to robots, split every fast robot collision into up to 12 sub-steps (the ball's
  // pairs still get theirs: a ball squeezed between two robots is bounded by its own
  // pairs).
  double max_robot_closing_per_substep = 0.016;
  int max_substeps = 16;        // cap on the adaptive sub-steps per decision
  int velocity_iterations = 8;  // Box2D solver iterations
  int position_iterations = 3;
  double half_duration = 300.0;  // (s); two halves. `--minutes M` sets M * 30 s.
  // Restart placement is exact; then every robot is moved by up to this much in x and y
  // (m) and turned by up to placement_heading_jitter (rad), uniformly, from the match's
  // RNG. The engine is otherwise deterministic, so without it two deterministic teams
  // would play the same game for every seed. 0 turns it off.
  double placement_jitter = 0.005;
  double placement_heading_jitter = 0.05;
  // The physics preset robot and ball were set from (engine/physics_preset.h); a label:
  // the values are robot and ball, explicit keys may have changed some of them.
  std::string physics = kDefaultPhysics;

  double Dt() const { return 1.0 / decision_hz; }
  std::int64_t TicksPerHalf() const;

  friend bool operator==(const MatchConfig&, const MatchConfig&) = default;
};

// Throws std::invalid_argument naming the key and the allowed range (with its unit) when
// a value is outside its table entry's range (engine/match_config_fields.h), and naming
// the fields when they do not fit together: at least one tick per half, and a field
// whose goal, areas, spots, corner triangles and centre circle fit inside its walls.
void ValidateMatchConfig(const MatchConfig& config);

}  // namespace pitchlab
