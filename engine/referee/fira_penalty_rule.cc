#include "engine/referee/fira_penalty_rule.h"

#include "engine/referee/fira_areas.h"
#include "engine/referee/rule_util.h"

namespace pitchlab {

std::optional<Call> FiraPenaltyRule::Observe(const TickFacts& facts) {
  const WorldState& w = *facts.world;
  const int goal = w.ball.pos.x > 0.0 ? 1 : -1;
  const int team = GoalOwner(goal, w.half);
  Call call;
  call.kind = CallKind::kFoul;
  call.team = team;
  call.restart = RestartKind::kPenaltyKick;
  call.restart_team = Opponent(team);
  if (FiraCount(w, team, FiraPenaltyArea(*facts.field, goal)) >= 4) {
    call.foul = FoulKind::kPenaltyAreaDefenders;
    call.rule = CallRule::kPenaltyAreaDefenders;
    return call;
  }
  if (FiraCount(w, team, FiraGoalArea(*facts.field, goal)) >= 2) {
    call.foul = FoulKind::kGoalAreaDefenders;
    call.rule = CallRule::kGoalAreaDefenders;
    return call;
  }
  return std::nullopt;
}

}  // namespace pitchlab
