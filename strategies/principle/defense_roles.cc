// The defense tactic (ball in the home half): the active defender goes for the ball and
// shoots it into the offensive zone; the passive defender cuts passes to the nearest
// opponent; the attacker and the supporter wait in the offensive zone, at two spots that
// cover the opponent half between them, for the counter-attack pass.
#include <algorithm>
#include <cmath>

#include "strategies/principle/behaviours.h"
#include "strategies/principle/rule_guards.h"
#include "strategies/skills/skills.h"

namespace pitchlab {

Vec2 DefenderShotTarget(const TeamView& view, const Roles& roles,
                        const PrincipleParams& p) {
  if (!p.defender_pass) return TheirGoalCentre(view);
  int best = -1;
  double best_distance = 0.0;
  for (Role role : {Role::kAttacker, Role::kSupporter}) {  // attacker first on ties
    const int r = RobotWithRole(roles, role);
    if (r < 0 || view.us[r].pos.x <= p.halfway_x) continue;
    const double d = Distance(view.us[r].pos, view.ball.pos);
    if (best < 0 || d < best_distance) {
      best = r;
      best_distance = d;
    }
  }
  return best >= 0 ? view.us[best].pos : WaitingSpot(Role::kAttacker, p);
}

ShotChoice Clearance(const TeamView& view, Vec2 preferred, const PrincipleParams& p) {
  const double cone = p.defender_clear_cone;
  // Near its own goal (the penalty area and the margin the guards keep round the goal
  // area) there is no room to line up behind the ball: any push away from the goal
  // centre will do.
  const Rect danger = Grow(PenaltyArea(*view.field, -1), p.area_margin);
  const Vec2 goal = OwnGoalCentre(view);
  return {preferred, [cone, danger, goal](Vec2 ball, Vec2 d) {
            return Forward(d, cone) ||
                   (danger.Contains(ball) && d.Dot(ball - goal) > 0.0);
          }};
}

namespace {

ShotChoice DefenderShot(const TeamView& view, const Roles& roles,
                        const PrincipleParams& p) {
  return Clearance(view, DefenderShotTarget(view, roles, p), p);
}

}  // namespace

Intent ActiveDefenderDefense(const TeamView& view, int robot, const Roles& roles,
                             const PrincipleParams& p) {
  return GoForBall(view, robot, DefenderShot(view, roles, p), p);
}

int MarkedOpponent(const TeamView& view, int robot, int previous,
                   const PrincipleParams& p) {
  // The opponent nearest to the ball is the one that would pass: leave it out.
  int passer = 0;
  for (int j = 1; j < kRobotsPerTeam; ++j) {
    if (Distance(view.them[j].pos, view.ball.pos) <
        Distance(view.them[passer].pos, view.ball.pos)) {
      passer = j;
    }
  }
  const Vec2 self = view.us[robot].pos;
  int best = -1;
  for (int j = 0; j < kRobotsPerTeam; ++j) {
    if (j == passer) continue;
    if (best < 0 ||
        Distance(view.them[j].pos, self) < Distance(view.them[best].pos, self)) {
      best = j;
    }
  }
  if (previous >= 0 && previous < kRobotsPerTeam && previous != passer &&
      Distance(view.them[previous].pos, self) <=
          Distance(view.them[best].pos, self) + p.passive_switch_margin) {
    return previous;
  }
  return best;
}

Vec2 MarkingPoint(const TeamView& view, int opponent, const PrincipleParams& p) {
  const Vec2 opp = view.them[opponent].pos;
  const Vec2 to_ball = view.ball.pos - opp;
  const double gap = std::min(p.passive_standoff, 0.5 * to_ball.Norm());
  return ClampToField(*view.field, opp + to_ball.Normalized() * gap,
                      0.5 * view.robot_size);
}

Intent PassiveDefenderDefense(const TeamView& view, int robot, const PrincipleParams& p,
                              BehaviourMemory& memory) {
  memory.marked_opponent = MarkedOpponent(view, robot, memory.marked_opponent, p);
  Intent intent;
  intent.target = MarkingPoint(view, memory.marked_opponent, p);
  intent.wheels = GoToPointAvoiding(view, robot, intent.target, p.skills);
  return intent;
}

Vec2 WaitingSpot(Role role, const PrincipleParams& p) {
  return role == Role::kSupporter ? Vec2{p.supporter_wait_x, p.supporter_wait_y}
                                  : Vec2{p.attacker_wait_x, p.attacker_wait_y};
}

Intent ForwardWaits(const TeamView& view, int robot, Role role,
                    const PrincipleParams& p) {
  Intent intent;
  intent.target = WaitingSpot(role, p);
  if (AtPoint(view, robot, intent.target, p.skills)) {
    // Waiting: face the ball (either end), ready for the pass.
    const Vec2 to_ball = view.ball.pos - view.us[robot].pos;
    intent.wheels =
        TurnToHeading(view, robot, std::atan2(to_ball.y, to_ball.x), p.skills);
  } else {
    intent.wheels = GoToPointAvoiding(view, robot, intent.target, p.skills);
  }
  return intent;
}

}  // namespace pitchlab
