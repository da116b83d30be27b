#include "strategies/simurosot_default/sample_motion.h"

#include <algorithm>
#include <cmath>

namespace pitchlab::sample_team {

namespace {
constexpr double kPiDegrees = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPiDegrees;
}  // namespace

double DirectionDegrees(double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  if (dx == 0.0 && dy == 0.0) return 90.0;
  return WrapDegrees(std::atan2(dy, dx) * kDegreesPerRadian);
}

void Velocity(Robot* robot, double vl, double vr) {
  robot->velocityLeft = vl;
  robot->velocityRight = vr;
}

void Position(Robot* robot, double x, double y, const SampleParams& p) {
  const double d = std::hypot(x - robot->pos.x, y - robot->pos.y);
  double error =
      WrapDegrees(DirectionDegrees(robot->pos.x, robot->pos.y, x, y) - robot->rotation);

  double gain = p.goto_gain5;
  if (d > p.goto_band1) {
    gain = p.goto_gain1;
  } else if (d > p.goto_band2) {
    gain = p.goto_gain2;
  } else if (d > p.goto_band3) {
    gain = p.goto_gain3;
  } else if (d > p.goto_band4) {
    gain = p.goto_gain4;
  }
  // The speed ramp: ~goto_speed * (1 - offset) far away, goto_speed * (0.5 - offset) at
  // the target.
  const double speed =
      p.goto_speed * (1.0 / (1.0 + std::exp(-p.goto_ramp_rate * d)) - p.goto_ramp_offset);

  if (std::abs(error) > p.goto_reverse_angle) {
    // Behind: the back end leads; its heading error is the front's plus 180 degrees.
    error = std::clamp(WrapDegrees(error + 180.0), -p.goto_reverse_max_error,
                       p.goto_reverse_max_error);
    if (d < p.goto_near_distance && std::abs(error) < p.goto_near_angle) {
      gain = p.goto_near_gain;
    }
    Velocity(robot, -speed - gain * error, -speed + gain * error);
  } else if (std::abs(error) < p.goto_forward_angle) {
    if (d < p.goto_near_distance && std::abs(error) < p.goto_near_angle) {
      gain = p.goto_near_gain;
    }
    Velocity(robot, speed - gain * error, speed + gain * error);
  } else {
    // Target to the side: turn in place.
    Velocity(robot, -p.goto_spin_gain * error, p.goto_spin_gain * error);
  }
}

void Angle(Robot* robot, double angle, const SampleParams& p) {
  double error = WrapDegrees(angle - robot->rotation);
  // Either end will do: fold the error into [-90, 90].
  if (error < -90.0) {
    error += 180.0;
  } else if (error > 90.0) {
    error -= 180.0;
  }
  double gain = 0.0;
  if (std::abs(error) > p.turn_wide_angle) {
    gain = p.turn_wide_gain;
  } else if (std::abs(error) > p.turn_narrow_angle) {
    gain = p.turn_narrow_gain;
  }
  Velocity(robot, -gain * error, gain * error);
}

void PredictBall(Environment* env) {
  const Vector3D& now = env->currentBall.pos;
  const Vector3D& last = env->lastBall.pos;
  env->predictedBall.pos.x = now.x + (now.x - last.x);
  env->predictedBall.pos.y = now.y + (now.y - last.y);
}

void NearBound2(Robot* robot, double vl, double vr, const Environment* env,
                const SampleParams& p) {
  const double x = robot->pos.x, y = robot->pos.y;
  const double r = WrapDegrees(robot->rotation);
  const auto slow = [&](double divisor) {
    if (vl > 0.0) vl /= divisor;
    if (vr > 0.0) vr /= divisor;
  };
  if (y > env->fieldBounds.top - p.guard_margin_y && r > p.guard_heading_min &&
      r < p.guard_heading_max) {
    slow(p.guard_divisor_y);
  }
  if (y < env->fieldBounds.bottom + p.guard_margin_y && r < -p.guard_heading_min &&
      r > -p.guard_heading_max) {
    slow(p.guard_divisor_y);
  }
  if (x > env->fieldBounds.right - p.guard_margin_x) slow(p.guard_divisor_x);
  if (x < env->fieldBounds.left + p.guard_margin_x) slow(p.guard_divisor_x);
  Velocity(robot, vl, vr);
}

}  // namespace pitchlab::sample_team
