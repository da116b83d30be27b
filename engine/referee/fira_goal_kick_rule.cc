#include "engine/referee/fira_goal_kick_rule.h"

#include "engine/referee/rule_util.h"

namespace pitchlab {

std::optional<Call> FiraGoalKickRule::Observe(const TickFacts& facts) {
  const WorldState& w = *facts.world;
  const FieldGeometry& f = *facts.field;
  keepers_.Observe(w, f);
  for (const int goal : {1, -1}) {
    const Rect penalty_area = FiraPenaltyArea(f, goal);
    if (!FiraInside(penalty_area, w.ball.pos)) continue;
    const int defender = GoalOwner(goal, w.half);
    const int attacker = Opponent(defender);
    Call call;
    call.kind = CallKind::kFoul;
    call.team = attacker;
    call.restart = RestartKind::kGoalKick;
    call.restart_team = defender;
    const int keeper = keepers_.of(defender);
    for (int r = 0; keeper >= 0 && r < kRobotsPerTeam; ++r) {
      if (FiraSquaresTouch(w.robots[defender][keeper], w.robots[attacker][r])) {
        call.foul = FoulKind::kGoalkeeperCharge;
        call.rule = CallRule::kGoalkeeperContact;
        return call;
      }
    }
    if (FiraCount(w, attacker, penalty_area) >= 4) {
      call.foul = FoulKind::kGoalAreaAttackers;
      call.rule = CallRule::kPenaltyAreaAttackers;
      return call;
    }
    if (FiraCount(w, attacker, FiraGoalArea(f, goal)) >= 2) {
      call.foul = FoulKind::kGoalAreaAttackers;
      call.rule = CallRule::kGoalAreaAttackers;
      return call;
    }
    return std::nullopt;  // the ball is in one penalty area at most
  }
  return std::nullopt;
}

}  // namespace pitchlab
