#include "engine/referee/goalkeeper_charge_rule.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/referee/rule_util.h"

namespace pitchlab {

static int CheckedPersistence(const RefereeConfig& config) {
  RequireAtLeastOne("goalkeeper_charge_ticks", config.goalkeeper_charge_ticks);
  return config.goalkeeper_charge_ticks;
}

GoalkeeperChargeRule::GoalkeeperChargeRule(const RefereeConfig& config)
    : PersistentFoulRule(FoulKind::kGoalkeeperCharge, RestartKind::kGoalKick,
                         CheckedPersistence(config)),
      ball_distance_(config.charge_ball_distance),
      squeeze_ticks_(config.charge_squeeze_ticks),
      knock_speed_(config.charge_knock_speed) {
  if (!std::isfinite(knock_speed_) || !(knock_speed_ >= 0.0)) {
    throw std::invalid_argument("referee.charge_knock_speed must be >= 0 (m/s), got " +
                                std::to_string(knock_speed_));
  }
  RequireAtLeastOne("charge_squeeze_ticks", config.charge_squeeze_ticks);
  if (!std::isfinite(ball_distance_) || !(ball_distance_ > 0.0)) {
    throw std::invalid_argument("referee.charge_ball_distance must be > 0 (m), got " +
                                std::to_string(ball_distance_));
  }
}

void GoalkeeperChargeRule::Reset() {
  PersistentFoulRule::Reset();
  squeeze_run_ = {0, 0};
}

bool GoalkeeperChargeRule::Violates(const TickFacts& facts, int team) const {
  const int keeper_team = Opponent(team);
  const WorldState& world = *facts.world;
  bool pushes = facts.goalkeeper_contacts[keeper_team] != 0;
  const Vec2 ball = world.ball.pos;
  // Pressed: the ball at both bodies, and in contact with one of them this tick (a ball
  // merely lying between two robots that stand still is not pushed).
  const bool ball_in_contact =
      (facts.ball_touch[keeper_team] & 1u) != 0 || facts.ball_touch[team] != 0;
  bool squeezed = false;
  if (ball_in_contact &&
      Distance(world.robots[keeper_team][0].pos, ball) <= ball_distance_) {
    for (const BodyState& robot : world.robots[team]) {
      if (Distance(robot.pos, ball) <= ball_distance_) squeezed = true;
    }
  }
  squeeze_run_[team] = squeezed ? squeeze_run_[team] + 1 : 0;
  // A push: pressed for a while, or pressed and knocked back towards its goal line.
  const BodyState& keeper = world.robots[keeper_team][0];
  const double back_speed = keeper.vel.x * OwnGoalSign(keeper_team, world.half);
  if (squeeze_run_[team] >= squeeze_ticks_ || (squeezed && back_speed >= knock_speed_)) {
    pushes = true;
  }
  if (!pushes) return false;
  const Rect area = GoalArea(*facts.field, OwnGoalSign(keeper_team, world.half));
  return RobotInArea(area, world.robots[keeper_team][0].pos, facts.robot_size);
}

}  // namespace pitchlab
