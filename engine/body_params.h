// Physical parameters of the robots and the ball, with units. Defaults are calibrated to
// the league facts (engine/referee/RULES.md, Robot dynamics calibration): top speed
// about 2.9 m/s, top turn rate about
// 67 degrees per 1/60 s cycle (70 rad/s), wheel track 8.3 cm, linear time constant about
// 17 cycles (0.28 s) and angular about 4 cycles (0.067 s).
// tests/engine/kinematics_test.cc checks the calibration.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pitchlab {

// How the motors follow the wheel commands (RobotParams::drive).
enum class DriveModel : std::uint8_t {
  kFirstOrder,     // "first_order": first-order lags linear_tau and angular_tau
  kTorqueLimited,  // "torque_limited": each wheel pushes with at most wheel_force
};
// The names by the enum's value (the first is the default).
const std::vector<std::string>& DriveModelNames();

// A differential-drive robot: a square body with two wheels on a common axle.
//
// Drive model (applied before every physics sub-step, PhysicsWorld::ApplyDrive in
// engine/physics_world.cc): the wheel speed commands are clamped to +-max_wheel_speed and
// turned into a commanded forward speed v* = (vl + vr) / 2 and turn rate w* = (vr - vl) /
// wheel_track. The motors push the body towards them like DC motors do: force = mass *
// (v* - v) / linear_tau and torque = inertia * (w* - w) / angular_tau, so an unloaded
// robot follows a command with these first-order time constants. Both are capped by tyre
// traction, so a robot that is pushed harder than its motors resist does move. Sideways,
// the tyres grip: the lateral velocity is cancelled by an impulse of at most lateral_grip
// * mass * g * dt, so a robot does not slide freely sideways, yet a strong enough push
// moves it.
//
// drive = torque_limited is the other model (FIRASim's robots: a motor of limited torque
// per wheel, engine/physics_preset.h): each sub-step asks for the impulse that would
// reach v* and w* at once (mass * (v* - v) and inertia * (w* - w)), splits it between
// the two wheels (right = forward / 2 + turn / wheel_track, left = forward / 2 - turn /
// wheel_track) and scales both down together until neither wheel pushes harder than
// wheel_force (so the robot keeps its commanded curvature): a robot from rest speeds up
// at a constant 2 * wheel_force / mass and turns up at wheel_force * wheel_track /
// inertia until it reaches its command. The traction caps and the sideways grip apply
// as in the first-order model; linear_tau and angular_tau are not used.
struct RobotParams {
  double size = 0.075;              // side of the square body (m)
  double mass = 0.45;               // (kg), calibrated (not in the rules)
  double wheel_track = 0.083;       // distance between the wheels (m)
  double max_wheel_speed = 2.9;     // per wheel (m/s): the straight-line top speed
  double linear_tau = 17.0 / 60.0;  // forward-speed time constant (s)
  double angular_tau = 4.0 / 60.0;  // turn-rate time constant (s)
  double traction = 2.0;            // longitudinal force cap / (mass * g) (dimensionless)
  double turn_traction = 2.0;       // torque cap / (mass * g * wheel_track / 2)
  double lateral_grip = 1.0;        // sideways force cap / (mass * g)
  double friction = 0.3;            // Box2D contact friction against robots and walls
  double restitution = 0.0;         // robot-robot and robot-wall bounce
  DriveModel drive = DriveModel::kFirstOrder;
  double wheel_force = 2.9;  // torque_limited: most force per wheel (N): torque / radius
  // Moment of inertia about the vertical axis (kg m^2); 0 = a uniform square body's,
  // mass * size^2 / 6. Set, it is the Box2D body's too (collisions feel it).
  double inertia = 0.0;

  friend bool operator==(const RobotParams&, const RobotParams&) = default;
};

// The ball: an orange golf ball rolling on the carpet.
// Rolling resistance is a constant deceleration (not Box2D's exponential damping), so a
// ball rolls a distance v^2 / (2 * rolling_deceleration) before it stops; below
// stop_speed it stops at once (FIRASim's ball does, below 0.01 m/s).
//
// Spin (slide_friction > 0): a rolling ball spins, and a bounce reverses its velocity
// but not its spin, so until the carpet has brought the two back together the ball
// slides, and sliding friction (slide_friction * g) slows it much harder than rolling
// does: the rolling velocity u (the speed at which the ball's bottom would be still)
// is kept beside v, and while they differ the slip s = v - u is cut by friction, v by
// slide_friction * g * dt along -s and u by 5/2 of that along +s (a solid sphere:
// m r^2 / I = 5/2), so the slip closes at 3.5 * slide_friction * g. A ball hit from
// rest ends rolling at 5/7 of its speed; one bounced straight back from a wall at
// restitution e ends at (2 - 5e) / 7 of its incoming speed. slide_friction = 0: the
// ball always rolls (u = v), the model of before.
struct BallParams {
  double radius = 0.02135;            // (m), diameter 0.0427
  double mass = 0.046;                // (kg)
  double rolling_deceleration = 0.9;  // (m/s^2): a 2 m/s ball stops after ~2.2 m
  double restitution = 0.6;           // bounce against walls and posts
  double friction = 0.1;              // Box2D contact friction
  // Bounce against robots: Box2D's mix, the larger of this and robot.restitution.
  double robot_restitution = 0.6;
  double stop_speed = 0.0;      // (m/s) below it the ball stops; 0: only at rest
  double slide_friction = 0.0;  // sliding friction coefficient on the carpet; 0: no spin

  friend bool operator==(const BallParams&, const BallParams&) = default;
};

inline constexpr double kGravity = 9.81;  // (m/s^2), for traction caps

}  // namespace pitchlab
