// Names of the referee's enums. They appear in JSON output and replays, so they are
// stable snake_case strings; never rename one without updating the readers.
#include "engine/referee/call.h"

namespace pitchlab {

const char* FoulKindName(FoulKind k) {
  switch (k) {
    case FoulKind::kNone:
      return "none";
    case FoulKind::kGoalAreaDefenders:
      return "goal_area_defenders";
    case FoulKind::kPenaltyAreaDefenders:
      return "penalty_area_defenders";
    case FoulKind::kGoalAreaAttackers:
      return "goal_area_attackers";
    case FoulKind::kGoalkeeperCharge:
      return "goalkeeper_charge";
    case FoulKind::kGoalkeeperHolding:
      return "goalkeeper_holding";
    case FoulKind::kCount:
      break;
  }
  return "unknown";
}

const char* CallKindName(CallKind k) {
  switch (k) {
    case CallKind::kNone:
      return "none";
    case CallKind::kGoal:
      return "goal";
    case CallKind::kDisallowedGoal:
      return "disallowed_goal";
    case CallKind::kFoul:
      return "foul";
    case CallKind::kGoalAreaStalemate:
      return "goal_area_stalemate";
    case CallKind::kFreeBall:
      return "free_ball";
    case CallKind::kHalfTime:
      return "half_time";
    case CallKind::kFullTime:
      return "full_time";
  }
  return "unknown";
}

const char* RestartKindName(RestartKind k) {
  switch (k) {
    case RestartKind::kNone:
      return "none";
    case RestartKind::kKickOff:
      return "kick_off";
    case RestartKind::kPenaltyKick:
      return "penalty_kick";
    case RestartKind::kGoalKick:
      return "goal_kick";
    case RestartKind::kFreeBall:
      return "free_ball";
  }
  return "unknown";
}

CallRule CallRuleOfFoul(FoulKind k) {
  switch (k) {
    case FoulKind::kGoalAreaDefenders:
      return CallRule::kGoalAreaDefenders;
    case FoulKind::kPenaltyAreaDefenders:
      return CallRule::kPenaltyAreaDefenders;
    case FoulKind::kGoalAreaAttackers:
      return CallRule::kGoalAreaAttackers;
    case FoulKind::kGoalkeeperCharge:
      return CallRule::kGoalkeeperCharge;
    case FoulKind::kGoalkeeperHolding:
      return CallRule::kGoalkeeperHolding;
    case FoulKind::kNone:
    case FoulKind::kCount:
      break;
  }
  return CallRule::kNone;
}

const char* CallRuleName(CallRule r) {
  switch (r) {
    case CallRule::kNone:
      return "none";
    case CallRule::kGoal:
      return "goal";
    case CallRule::kGoalAreaDefenders:
      return "goal_area_defenders";
    case CallRule::kPenaltyAreaDefenders:
      return "penalty_area_defenders";
    case CallRule::kGoalAreaAttackers:
      return "goal_area_attackers";
    case CallRule::kGoalkeeperCharge:
      return "goalkeeper_charge";
    case CallRule::kGoalkeeperHolding:
      return "goalkeeper_holding";
    case CallRule::kStalemate:
      return "stalemate";
    case CallRule::kWallPin:
      return "wall_pin";
    case CallRule::kHalfTime:
      return "half_time";
    case CallRule::kFullTime:
      return "full_time";
    case CallRule::kPenaltyAreaAttackers:
      return "penalty_area_attackers";
    case CallRule::kGoalkeeperContact:
      return "goalkeeper_contact";
    case CallRule::kCount:
      break;
  }
  return "unknown";
}

}  // namespace pitchlab
