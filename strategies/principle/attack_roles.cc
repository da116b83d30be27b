// The attack tactic (ball in the opponent half): the two defenders hold lines in their
// zones of the home half, following the ball parallel to the goal line; the supporter
// follows the ball along a line parallel to the touchline; the attacker intercepts the
// ball and shoots at the goal.
#include <algorithm>
#include <cmath>

#include "strategies/principle/behaviours.h"
#include "strategies/principle/rule_guards.h"
#include "strategies/skills/skills.h"

namespace pitchlab {

double DefenseLineX(const TeamView& view, Role role, const PrincipleParams& p) {
  const double from_goal =
      role == Role::kActiveDefender ? p.active_defense_line : p.passive_defense_line;
  return -view.field->HalfLength() + from_goal;
}

Intent DefenderHoldsLine(const TeamView& view, int robot, Role role,
                         const PrincipleParams& p) {
  const double x = DefenseLineX(view, role, p);
  const double reach =
      role == Role::kActiveDefender ? p.active_defense_reach : p.passive_defense_reach;
  Intent intent;
  intent.target = HoldLineTarget(view, x, -reach, reach, p.skills);
  intent.wheels = HoldLine(view, robot, x, -reach, reach, p.skills);
  return intent;
}

Vec2 SupporterPoint(const TeamView& view, const PrincipleParams& p,
                    BehaviourMemory& memory) {
  const Vec2 ball = view.ball.pos;
  // The supporter's line is on the side away from the ball; it changes sides only once
  // the ball is clearly over the centre line.
  if (memory.supporter_side == 0) {
    memory.supporter_side = ball.y >= 0.0 ? -1 : 1;
  } else if (memory.supporter_side < 0 && ball.y < -p.supporter_side_hysteresis) {
    memory.supporter_side = 1;
  } else if (memory.supporter_side > 0 && ball.y > p.supporter_side_hysteresis) {
    memory.supporter_side = -1;
  }
  const double lo = std::min(p.supporter_min_x, p.supporter_max_x);
  const double hi = std::max(p.supporter_min_x, p.supporter_max_x);
  return {std::clamp(ball.x - p.supporter_x_offset, lo, hi),
          memory.supporter_side * p.supporter_line_y};
}

Intent SupporterAttack(const TeamView& view, int robot, const PrincipleParams& p,
                       BehaviourMemory& memory) {
  Intent intent;
  intent.target = SupporterPoint(view, p, memory);
  intent.wheels = GoToPointAvoiding(view, robot, intent.target, p.skills);
  return intent;
}

bool ShotBlockedBy(Vec2 ball, Vec2 direction, Vec2 obstacle, double clearance) {
  const Vec2 rel = obstacle - ball;
  return rel.Dot(direction) > 0.0 && std::abs(direction.Cross(rel)) < clearance;
}

ShotChoice GoalShot(const TeamView& view, const PrincipleParams& p) {
  // The field outlives every view; the rest is copied.
  const FieldGeometry* field = view.field;
  const double margin = p.shot_margin;
  const int keeper = TheirGoalkeeper(view);
  const bool has_keeper = keeper >= 0;
  const Vec2 keeper_pos = has_keeper ? view.them[keeper].pos : Vec2{};
  // A shot passing nearer than this to the keeper's centre hits it: half its diagonal
  // plus the ball's radius.
  const double clearance = std::sqrt(0.5) * view.robot_size + view.ball_radius;
  // The goal centre is the shot that needs lining up; one the robot is already lined up
  // for is taken if it goes in past the goalkeeper. (Aiming at the corner away from the
  // goalkeeper instead was tried: the lining up it needs lost the ball too often.)
  return {TheirGoalCentre(view),
          [field, margin, has_keeper, keeper_pos, clearance](Vec2 ball, Vec2 d) {
            return OnTarget(*field, ball, d, margin) &&
                   !(has_keeper && ShotBlockedBy(ball, d, keeper_pos, clearance));
          }};
}

Intent AttackerAttack(const TeamView& view, int robot, const PrincipleParams& p) {
  return GoForBall(view, robot, GoalShot(view, p), p);
}

}  // namespace pitchlab
