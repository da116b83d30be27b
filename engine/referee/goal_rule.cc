#include "engine/referee/goal_rule.h"

#include <cmath>

#include "engine/referee/rule_util.h"

namespace pitchlab {

GoalRule::GoalRule(const RefereeConfig& config)
    : fira_(config.profile == RefereeProfile::kFira) {}

int GoalRule::GoalEntered(const FieldGeometry& field, Vec2 ball, double ball_radius) {
  if (std::abs(ball.y) > field.HalfGoalWidth()) return 0;
  const double depth = std::abs(ball.x);
  if (depth < field.HalfLength() + ball_radius) return 0;
  if (depth > field.HalfLength() + field.goal_depth) return 0;
  return ball.x > 0.0 ? 1 : -1;
}

int GoalRule::FiraGoalEntered(const FieldGeometry& field, Vec2 ball, double ball_radius) {
  const double r = ball_radius;
  const double w = field.HalfGoalWidth();
  if (!(ball.y > -w - r && ball.y < w - r)) return 0;
  const double depth = std::abs(ball.x);
  if (!(depth > field.HalfLength() + r &&
        depth < field.HalfLength() + field.goal_depth - r))
    return 0;
  return ball.x > 0.0 ? 1 : -1;
}

std::optional<Call> GoalRule::Observe(const TickFacts& facts) {
  const Vec2 ball = facts.world->ball.pos;
  const int goal = fira_ ? FiraGoalEntered(*facts.field, ball, facts.ball_radius)
                         : GoalEntered(*facts.field, ball, facts.ball_radius);
  if (goal == 0) return std::nullopt;
  const int conceding = GoalOwner(goal, facts.world->half);
  Call call;
  call.kind = CallKind::kGoal;
  call.team = Opponent(conceding);
  call.own_goal = last_touch_team_ == conceding;
  call.restart = RestartKind::kKickOff;
  call.restart_team = conceding;
  call.rule = CallRule::kGoal;
  return call;
}

}  // namespace pitchlab
