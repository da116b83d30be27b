// The goalkeeper, the paper's only static role (robot 0, both tactics): back into its
// zone when outside it; inside, track the ball on a line parallel to the goal line,
// clamped to the goal mouth; clear a ball that reaches the goal area (no field robot may
// enter it, see rule_guards.h, so this is the goalkeeper's job alone).
#include <algorithm>
#include <cmath>

#include "strategies/principle/behaviours.h"
#include "strategies/skills/skills.h"

namespace pitchlab {

namespace {
constexpr int kKeeper = 0;
}  // namespace

Rect GoalkeeperZone(const TeamView& view, const PrincipleParams& p) {
  const double goal_line = -view.field->HalfLength();
  return {goal_line, -p.keeper_zone_half_width, goal_line + p.keeper_zone_depth,
          p.keeper_zone_half_width};
}

double GoalkeeperLineX(const TeamView& view, const PrincipleParams& p) {
  return -view.field->HalfLength() + p.keeper_line;
}

bool GoalkeeperClears(const TeamView& view, const PrincipleParams& p) {
  const Rect area = GoalArea(*view.field, -1);
  // At least as far out as field robots are kept from the area (rule_guards.h), so a
  // ball next to it always has someone to play it.
  const double margin = std::max(p.keeper_clear_margin, p.area_margin);
  const Rect grown{area.min_x, area.min_y - margin, area.max_x + margin,
                   area.max_y + margin};
  // A ball already behind the goal line is in the net or about to be: nothing to clear.
  return grown.Contains(view.ball.pos) && view.ball.pos.x >= area.min_x;
}

Vec2 ClearingTarget(const TeamView& view, const PrincipleParams& p) {
  const double side = view.ball.pos.y >= 0.0 ? 1.0 : -1.0;
  const Vec2 direction{std::cos(p.keeper_clear_angle),
                       side * std::sin(p.keeper_clear_angle)};
  // Only the direction matters to the kick; half a field's length away is up the field.
  return view.ball.pos + direction * view.field->HalfLength();
}

ShotChoice KeeperClearance(const TeamView& view, const PrincipleParams& p) {
  const double cone = p.keeper_clear_angle;
  return {ClearingTarget(view, p),
          [cone](Vec2 /*ball*/, Vec2 d) { return Forward(d, cone); }};
}

Intent GoalkeeperIntent(const TeamView& view, const PrincipleParams& p) {
  Intent intent;
  if (GoalkeeperClears(view, p)) {
    intent.target = view.ball.pos;
    intent.goes_for_ball = true;
    const Vec2 shot = ShotTarget(view, kKeeper, view.ball.pos, KeeperClearance(view, p));
    intent.wheels = KickBall(view, kKeeper, view.ball.pos, shot, p.skills);
    return intent;
  }
  const double line_x = GoalkeeperLineX(view, p);
  const double reach = p.keeper_reach;
  intent.target = HoldLineTarget(view, line_x, -reach, reach, p.skills);
  if (!GoalkeeperZone(view, p).Contains(view.us[kKeeper].pos)) {
    intent.wheels =
        GoToPoint(view, kKeeper, intent.target, p.skills);  // back into the zone
  } else {
    intent.wheels = HoldLine(view, kKeeper, line_x, -reach, reach, p.skills);
  }
  return intent;
}

}  // namespace pitchlab
