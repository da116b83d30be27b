#include "engine/referee/goalkeeper_holding_rule.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/referee/rule_util.h"

namespace pitchlab {

namespace {
void RequirePositive(const char* field, double value, const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(std::string("referee.") + field + " must be > 0 (" +
                                unit + "), got " + std::to_string(value));
  }
}
}  // namespace

GoalkeeperHoldingRule::GoalkeeperHoldingRule(const RefereeConfig& config)
    : hold_time_(config.goalkeeper_hold_time),
      hold_distance_(config.goalkeeper_hold_distance) {
  RequirePositive("goalkeeper_hold_time", hold_time_, "s");
  RequirePositive("goalkeeper_hold_distance", hold_distance_, "m");
}

bool GoalkeeperHoldsBall(const TickFacts& facts, int team, double hold_distance) {
  const WorldState& world = *facts.world;
  const Rect area = GoalArea(*facts.field, OwnGoalSign(team, world.half));
  if (!area.Contains(world.ball.pos)) return false;
  return Distance(world.robots[team][0].pos, world.ball.pos) <= hold_distance;
}

std::optional<Call> GoalkeeperHoldingRule::Observe(const TickFacts& facts) {
  for (int t = 0; t < kTeams; ++t) {
    held_ticks_[t] =
        GoalkeeperHoldsBall(facts, t, hold_distance_) ? held_ticks_[t] + 1 : 0;
  }
  // "More than" the hold time: one tick beyond it.
  const std::int64_t limit = TicksFor(hold_time_, facts.dt) + 1;
  for (int t = 0; t < kTeams; ++t) {  // home first: a fixed order
    if (held_ticks_[t] < limit) continue;
    held_ticks_[t] = 0;
    Call call;
    call.kind = CallKind::kFoul;
    call.team = t;
    call.foul = FoulKind::kGoalkeeperHolding;
    call.rule = CallRule::kGoalkeeperHolding;
    call.restart = RestartKind::kPenaltyKick;
    call.restart_team = Opponent(t);
    return call;
  }
  return std::nullopt;
}

}  // namespace pitchlab
