#include "strategies/skills/guard.h"

#include <algorithm>
#include <cmath>

#include "strategies/skills/ball.h"
#include "strategies/skills/drive.h"
#include "strategies/skills/field.h"

namespace pitchlab {

Vec2 HoldLineTarget(const TeamView& view, double line_x, double y_min, double y_max,
                    const SkillParams& p, double y_offset) {
  const double y = BallYAtLine(view, line_x, p) + y_offset;
  return {line_x, std::clamp(y, std::min(y_min, y_max), std::max(y_min, y_max))};
}

WheelCommand HoldLine(const TeamView& view, int robot, double line_x, double y_min,
                      double y_max, const SkillParams& p, double y_offset) {
  const BodyState& self = view.us[robot];
  const Vec2 target = HoldLineTarget(view, line_x, y_min, y_max, p, y_offset);
  if (std::abs(self.pos.x - line_x) > p.line_tolerance) {
    return GoToPoint(view, robot, target, p);
  }
  const double dy = target.y - self.pos.y;
  if (std::abs(dy) <= p.position_tolerance) {
    return TurnToHeading(view, robot, 0.5 * kPi, p, /*either_end=*/true);
  }
  // On the line: head for the target; the small x error in the aim keeps it there.
  return GoToPoint(view, robot, target, p);
}

Vec2 AvoidingDirection(const TeamView& view, int robot, Vec2 target,
                       const SkillParams& p) {
  const Vec2 self = view.us[robot].pos;
  const Vec2 to = target - self;
  const double distance = to.Norm();
  if (distance == 0.0 || p.avoid_radius <= 0.0) return to.Normalized();
  const Vec2 direction = to / distance;

  // Every other robot, ours first, then theirs: a fixed order, so ties resolve alike.
  Vec2 others[2 * kRobotsPerTeam - 1];
  int n = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (i != robot) others[n++] = view.us[i].pos;
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) others[n++] = view.them[i].pos;

  const Vec2* blocking = nullptr;
  double nearest = distance;
  for (int i = 0; i < n; ++i) {
    const Vec2 d = others[i] - self;
    const double along = d.Dot(direction);
    if (along <= 0.0 || along >= nearest) continue;
    if (std::abs(direction.Cross(d)) >= p.avoid_radius) continue;
    nearest = along;
    blocking = &others[i];
  }
  Vec2 result = direction;
  if (blocking != nullptr) {
    const Vec2 d = *blocking - self;
    const double r = d.Norm();
    // Pass on the side away from it: to the right of one left of the path.
    const double side = direction.Cross(d) > 0.0 ? -1.0 : 1.0;
    const double offset = r > p.avoid_radius ? std::asin(p.avoid_radius / r) : 0.5 * kPi;
    result = d.Normalized().Rotated(side * offset);
  }
  for (int i = 0; i < n; ++i) result += Repulsion(self, others[i], p);
  const Vec2 unit = result.Normalized();
  return unit == Vec2{} ? direction : unit;
}

WheelCommand GoToPointAvoiding(const TeamView& view, int robot, Vec2 target,
                               const SkillParams& p) {
  const Vec2 self = view.us[robot].pos;
  const double distance = Distance(self, target);
  if (distance <= p.position_tolerance) return {};
  const Vec2 aim = self + AvoidingDirection(view, robot, target, p) * distance;
  return DriveTowards(view, robot, aim, std::min(p.max_speed, p.position_gain * distance),
                      p);
}

WheelCommand WallGuard(const TeamView& view, int robot, WheelCommand cmd,
                       const SkillParams& p) {
  if (p.wall_margin <= 0.0) return cmd;
  const BodyState& self = view.us[robot];
  const FieldGeometry& f = *view.field;
  const double forward = 0.5 * (cmd.left + cmd.right);
  if (forward == 0.0) return cmd;
  const Vec2 motion = UnitFromAngle(self.heading) * (forward > 0.0 ? 1.0 : -1.0);
  const double half = 0.5 * view.robot_size;
  // Distance along the motion to the nearest wall it is heading for (clearance from
  // the robot's edge over the motion's component towards that wall), so driving along
  // a wall is not slowed.
  double distance = p.wall_margin;
  auto consider = [&](double component, double clearance) {
    if (component > 0.0)
      distance = std::min(distance, std::max(0.0, clearance) / component);
  };
  consider(motion.y, f.HalfWidth() - self.pos.y - half);
  consider(-motion.y, f.HalfWidth() + self.pos.y - half);
  if (std::abs(self.pos.y) > f.HalfGoalWidth() - half) {  // the goal mouth is open
    consider(motion.x, f.HalfLength() - self.pos.x - half);
    consider(-motion.x, f.HalfLength() + self.pos.x - half);
  }
  const double factor =
      std::clamp(distance / p.wall_margin, std::clamp(p.wall_min_speed, 0.0, 1.0), 1.0);
  const double half_difference = 0.5 * (cmd.right - cmd.left);
  const double scaled = forward * factor;
  return ClampWheels({scaled - half_difference, scaled + half_difference},
                     view.max_wheel_speed);
}

}  // namespace pitchlab
