#include "engine/referee/stalemate_rule.h"

#include <stdexcept>
#include <string>

#include "engine/referee/goalkeeper_holding_rule.h"
#include "engine/referee/rule_util.h"

namespace pitchlab {

StalemateRule::StalemateRule(const RefereeConfig& config)
    : ball_step_(config.stalemate_ball_step),
      time_(config.stalemate_time),
      hold_distance_(config.goalkeeper_hold_distance) {
  if (!(time_ > 0.0)) {
    throw std::invalid_argument("referee.stalemate_time must be > 0 (s), got " +
                                std::to_string(time_));
  }
  if (!(ball_step_ >= 0.0)) {
    throw std::invalid_argument("referee.stalemate_ball_step must be >= 0 (m), got " +
                                std::to_string(ball_step_));
  }
}

std::optional<Call> StalemateRule::Observe(const TickFacts& facts) {
  const Vec2 ball = facts.world->ball.pos;
  if (Distance(ball, facts.ball_prev) <= ball_step_) {
    ++still_ticks_;
  } else {
    still_ticks_ = 0;
  }
  if (still_ticks_ < TicksFor(time_, facts.dt)) return std::nullopt;

  Call call;
  call.rule = CallRule::kStalemate;
  for (int goal : {-1, 1}) {
    if (GoalArea(*facts.field, goal).Contains(ball)) {
      const int owner = GoalOwner(goal, facts.world->half);
      // Held by its goalkeeper: the holding rule's penalty, not a goal kick.
      if (GoalkeeperHoldsBall(facts, owner, hold_distance_)) return std::nullopt;
      still_ticks_ = 0;
      call.kind = CallKind::kGoalAreaStalemate;
      call.team = owner;
      call.restart = RestartKind::kGoalKick;
      call.restart_team = owner;
      return call;
    }
  }
  still_ticks_ = 0;
  call.kind = CallKind::kFreeBall;
  call.spot = ball;
  call.restart = RestartKind::kFreeBall;
  call.restart_team = -1;
  return call;
}

}  // namespace pitchlab
