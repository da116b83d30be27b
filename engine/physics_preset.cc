#include "engine/physics_preset.h"

#include <stdexcept>

namespace pitchlab {

const std::vector<std::string>& DriveModelNames() {
  static const std::vector<std::string> names = {"first_order", "torque_limited"};
  return names;
}

namespace {

// FIRASim's robot and ball, row by row of the measured table (docs/physics.md).
PhysicsParams FiraSim() {
  PhysicsParams p;
  RobotParams& r = p.robot;
  r.size = 0.10;            // its robot's body (m)
  r.mass = 4.36;            // body, wheels and the rest (kg)
  r.max_wheel_speed = 2.9;  // top speed at full command: 2.90 m/s
  // Top turn rate with the wheels at +-full: 56.5 rad/s = 2 * 2.9 / track.
  r.wheel_track = 2.0 * 2.9 / 56.5;
  r.drive = DriveModel::kTorqueLimited;
  // From rest it speeds up at a constant ~1.29 m/s^2 (0.2 N m per wheel motor, held back
  // by its two caster balls, which slide when it drives forward): 2 * wheel_force / mass.
  r.wheel_force = 1.29 * r.mass / 2.0;
  // Its turn rate ramps at ~129 rad/s^2 and takes 0.30 s to 63% of the top rate; a
  // constant ramp cannot give both (0.632 * 56.5 / 129 = 0.277 s: FIRASim's slows near
  // the top), so 124 rad/s^2, 4% off each: wheel_force * wheel_track / inertia = 124.
  r.inertia = r.wheel_force * r.wheel_track / 124.0;
  BallParams& b = p.ball;
  b.radius = 0.0215;  // its configuration's ball (m)
  b.mass = 0.043;     // (kg)
  // A rolling ball slows at a constant 0.70 m/s^2 (its friction force, 0.05 m g, on a
  // ball that also spins); below 0.01 m/s FIRASim stops slowing it (it rolls on at that
  // speed): the nearest this ball model comes is stopping it there.
  b.rolling_deceleration = 0.70;
  b.stop_speed = 0.01;
  b.restitution = 0.5;  // ball-wall restitution 0.5: half the normal speed kept
  // Head-on hits at 2.9 and 1.0 m/s send the ball off at 1.11 and 1.05 times the
  // robot's speed in the table this was fitted to (ODE's soft contact; its nominal
  // ball-robot restitution is 0): one restitution for both. Measured since (tools/
  // firasim_curves) the peak is one frame's and moves with the gap, 1.00-1.17; on the
  // committed stage 1.02 and 1.10, which this gives within 5%.
  b.robot_restitution = 0.09;
  // 0.2 s after a normal bounce at 1.5 m/s the ball keeps 0.18 of its incoming speed,
  // not the 0.50 the restitution leaves: its spin still drives it towards the wall (in
  // FIRASim it hops off the wall and the landing takes the speed in one step).
  // Sliding friction that takes 0.50 to 0.18 in 0.2 s at 1.5 m/s: 0.32 * 1.5 / (g * 0.2).
  // (The table's speed: pitchlab's default ball keeps 0.46 = 0.58 - 0.9 * 0.2 / 1.5.)
  b.slide_friction = 0.32 * 1.5 / (kGravity * 0.2);
  return p;
}

}  // namespace

std::vector<std::string> PhysicsPresetNames() { return {kDefaultPhysics, "firasim"}; }

PhysicsParams PhysicsPreset(std::string_view name) {
  if (name == kDefaultPhysics) return {};
  if (name == "firasim") return FiraSim();
  std::string allowed;
  for (const std::string& n : PhysicsPresetNames())
    allowed += (allowed.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown physics preset '" + std::string(name) +
                              "'; allowed: " + allowed);
}

}  // namespace pitchlab
