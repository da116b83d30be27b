// Positional skills: hold a line parallel to the goal line while tracking the ball,
// keep clear of other robots, and slow down near the walls. Team frame, stateless, as
// strategies/skills/drive.h.
#pragma once

#include "engine/team.h"
#include "strategies/skills/skill_params.h"

namespace pitchlab {

// Holds the line x = `line_x` (parallel to the goal line), at the y where the ball
// will cross it (BallYAtLine) plus `y_offset`, limited to [y_min, y_max] (m). Off the
// line by more than line_tolerance it goes back onto it; on it, it shuttles along it
// and, arrived, faces along the line (+-y) ready to move.
WheelCommand HoldLine(const TeamView& view, int robot, double line_x, double y_min,
                      double y_max, const SkillParams& p, double y_offset = 0.0);
// The point HoldLine is heading for.
Vec2 HoldLineTarget(const TeamView& view, double line_x, double y_min, double y_max,
                    const SkillParams& p, double y_offset = 0.0);

// The push away from a robot at `obstacle` for a robot at `self`: away from it,
// growing linearly from 0 at avoid_radius (centre distance) to avoid_gain at contact.
// Inline: AvoidingDirection calls it for nine robots a call, most of them far.
inline Vec2 Repulsion(Vec2 self, Vec2 obstacle, const SkillParams& p) {
  const Vec2 away = self - obstacle;
  // Most obstacles are far: settle those without the square root (it was most of the
  // time of a team that steers around robots). The relative margin, far above the
  // rounding of the square and the root, keeps this to obstacles the exact test below
  // rejects too, so the result is the same.
  const double far = p.avoid_radius * p.avoid_radius * (1.0 + 1e-9);
  if (away.SquaredNorm() > far) return {};
  const double r = away.Norm();
  if (r >= p.avoid_radius || r == 0.0) return {};
  return away * (p.avoid_gain * (p.avoid_radius - r) / (p.avoid_radius * r));
}
// The unit direction to drive in towards `target`, keeping clear of the other robots
// (both teams): the nearest robot in the way (ahead, before the target, less than
// avoid_radius off the straight path) is passed on a tangent to the circle of radius
// avoid_radius round it, on the side away from it; any robot nearer than avoid_radius
// adds its Repulsion.
Vec2 AvoidingDirection(const TeamView& view, int robot, Vec2 target,
                       const SkillParams& p);
// GoToPoint that keeps clear of robots in the way (same speeds and stopping).
WheelCommand GoToPointAvoiding(const TeamView& view, int robot, Vec2 target,
                               const SkillParams& p);

// Scales the forward part of `cmd` down when robot `robot` drives towards a wall that
// is nearer than wall_margin along its motion (from the robot's edge), linearly down to
// wall_min_speed at contact. The goal mouth counts as open. Turning is left as it is.
WheelCommand WallGuard(const TeamView& view, int robot, WheelCommand cmd,
                       const SkillParams& p);

}  // namespace pitchlab
