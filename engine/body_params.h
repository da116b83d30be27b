// Physical parameters of the robots and the ball, with units. Defaults are calibrated to
// the league facts (engine/referee/RULES.md, Robot dynamics calibration): top speed
// about 2.9 m/s, top turn rate about
// 67 degrees per 1/60 s cycle (70 rad/s), wheel track 8.3 cm, linear time constant about
// 17 cycles (0.28 s) and angular about 4 cycles (0.067 s).
// tests/engine/kinematics_test.cc checks the calibration.
#pragma once

namespace pitchlab {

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

  friend bool operator==(const RobotParams&, const RobotParams&) = default;
};

// The ball: an orange golf ball rolling on the carpet.
// Rolling resistance is a constant deceleration (not Box2D's exponential damping), so a
// ball rolls a distance v^2 / (2 * rolling_deceleration) before it stops.
struct BallParams {
  double radius = 0.02135;            // (m), diameter 0.0427
  double mass = 0.046;                // (kg)
  double rolling_deceleration = 0.9;  // (m/s^2): a 2 m/s ball stops after ~2.2 m
  double restitution = 0.6;           // bounce against walls and robots
  double friction = 0.1;              // Box2D contact friction

  friend bool operator==(const BallParams&, const BallParams&) = default;
};

inline constexpr double kGravity = 9.81;  // (m/s^2), for traction caps

}  // namespace pitchlab
