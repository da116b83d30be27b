// The Box2D world of a match: static field blocks, ten differential-drive robots and
// the ball. Private to the engine (strategies never see Box2D).
//
// Scale: Box2D is tuned for objects of 0.1 to 10 units, and its slop (0.005 units) and
// polygon skin (0.01 units) would be 5 mm and 1 cm at 1 unit = 1 m, which is large next
// to a 7.5 cm robot and a 4.3 cm ball. So Box2D runs in decimetres (kUnitsPerMeter):
// slop 0.5 mm, skin 1 mm, and the per-step translation cap (2 units) is 0.2 m, 12 m/s at
// 60 Hz. Everything outside this file is in metres.
//
// Tunnelling: Box2D's continuous collision (time-of-impact) is off. It costs about a
// third of a step, and Box2D 2.4.1 bumps global counters (b2_gjkCalls, b2_toiCalls) on
// every query, which makes threads contend. Instead each decision is cut into sub-steps
// short enough that the ball closes on no robot, wall or post by more than
// MatchConfig::max_closing_per_substep (8 mm) in one sub-step, so its centre can never
// get past a surface, and no two robots close by more than max_robot_closing_per_substep
// (16 mm: they are 75 mm wide, and the ball's 8 mm for them split fast robot crashes
// into up to 12 sub-steps). Sub-steps are only added on the ticks where something fast
// is about to hit; the walls are solid blocks (not thin edges), so nothing can end up
// behind them.
//
// Sleeping: a robot commanded to stand still (both wheels 0) gets its drive impulses
// without waking it, so once it and everything touching it have been at rest for
// Box2D's 0.5 s it sleeps and costs no solver, integration or broad-phase work. Any
// touch wakes it (Box2D's islands), a command to move wakes it, and SetState wakes every
// body.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "engine/match_config.h"
#include "engine/team.h"
#include "engine/world_state.h"

class b2World;
class b2Body;
class b2ContactListener;

namespace pitchlab {

inline constexpr double kUnitsPerMeter = 10.0;

// Contacts seen during one decision (all its sub-steps).
struct StepContacts {
  std::array<std::uint8_t, kTeams> ball_touch{0, 0};
  std::array<std::uint8_t, kTeams> goalkeeper_contacts{0, 0};
};

// A wall segment of the field's boundary (m), for distance queries.
struct WallSegment {
  Vec2 a, b;
};
// The boundary of the playing volume (field with corner triangles and goal pockets) as
// a closed polygon of segments.
std::vector<WallSegment> FieldBoundary(const FieldGeometry& field);

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const MatchConfig& config);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Teleports every body to `state` (poses and velocities).
  void SetState(const WorldState& state);
  // Copies poses and velocities into `state` (other fields untouched).
  void ReadState(WorldState& state) const;

  // Advances one decision period with these wheel commands (already clamped). Returns
  // the number of sub-steps taken.
  int Step(const std::array<std::array<WheelCommand, kRobotsPerTeam>, kTeams>& wheels,
           StepContacts& contacts);

  // Steps Box2D alone, with no drive model and no sub-step logic (the benchmark floor).
  void StepBox2dOnly(double dt);
  b2World& box2d() { return *world_; }

 private:
  void ApplyDrive(
      const std::array<std::array<WheelCommand, kRobotsPerTeam>, kTeams>& wheels,
      double h);
  void ApplyRollingResistance(double h);
  double SafeSubstep(double h_nominal) const;
  void CollectContacts(StepContacts& contacts) const;

  MatchConfig config_;
  std::unique_ptr<b2World> world_;
  // Sets ball-robot contacts' restitution when it is not the ball's against the walls
  // (BallParams::robot_restitution); null: Box2D's own mix.
  std::unique_ptr<b2ContactListener> ball_robot_bounce_;
  std::array<std::array<b2Body*, kRobotsPerTeam>, kTeams> robots_{};
  b2Body* ball_ = nullptr;
  std::vector<WallSegment> walls_;
  double robot_inertia_ = 0.0;  // (kg m^2)
  // The ball's rolling velocity (m/s): its velocity while it rolls, its spin's when it
  // slides (BallParams::slide_friction > 0; otherwise unused).
  Vec2 ball_roll_;
  double robot_bound_radius_ = 0.0;  // half diagonal (m)
};

}  // namespace pitchlab
