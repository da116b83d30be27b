// A referee's call: what the rules decided this tick.
#pragma once

#include <cstdint>

#include "engine/vec2.h"

namespace pitchlab {

enum class FoulKind : std::uint8_t {
  kNone = 0,
  kGoalAreaDefenders,     // > 1 defender in its own goal area -> penalty kick
  kPenaltyAreaDefenders,  // > 3 defenders in its own penalty area -> penalty kick
  kGoalAreaAttackers,     // > 1 attacker in the opponents' goal area -> goal kick
  kGoalkeeperCharge,      // pushing the goalkeeper in its goal area -> goal kick
  kGoalkeeperHolding,     // goalkeeper holding the ball in its goal area > 10 s
                          //   -> penalty kick for the opponents
  kCount
};
const char* FoulKindName(FoulKind k);

enum class CallKind : std::uint8_t {
  kNone = 0,
  kGoal,               // `team` scored (it may be an own goal: see own_goal)
  kDisallowedGoal,     // `team` would have scored; the restart is for its foul
  kFoul,               // `team` fouled (see foul)
  kGoalAreaStalemate,  // stalemate in `team`'s own goal area -> goal kick for `team`
  kFreeBall,           // stalemate elsewhere (or ball pinned): free ball at `spot`
  kHalfTime,           // end of the first half
  kFullTime,           // end of the match
};
const char* CallKindName(CallKind k);

// The restart that follows a call.
enum class RestartKind : std::uint8_t {
  kNone = 0,
  kKickOff,      // `restart_team` kicks off
  kPenaltyKick,  // `restart_team` takes it, at the offender's penalty spot
  kGoalKick,     // `restart_team` (the defending side) kicks from its goal area
  kFreeBall,     // at `spot`; `restart_team` is -1 (nobody's)
};
const char* RestartKindName(RestartKind k);

// The rule that made a call, so that calls of one kind made by different rules (a
// stalemate free ball and a pinned-ball free ball) are told apart in every output. The
// names (CallRuleName) are the rules' Name() strings (engine/referee/*_rule.h) and
// "half_time" / "full_time" for the clock. Values are stored in replays (engine/replay.h,
// version 3): append new rules before kCount, never renumber.
enum class CallRule : std::uint8_t {
  kNone = 0,
  kGoal,
  kGoalAreaDefenders,
  kPenaltyAreaDefenders,
  kGoalAreaAttackers,
  kGoalkeeperCharge,
  kGoalkeeperHolding,  // engine/referee/goalkeeper_holding_rule.h
  kStalemate,
  kWallPin,
  kHalfTime,
  kFullTime,
  // The official referee's (referee.profile = fira,
  // engine/referee/fira_goal_kick_rule.h):
  kPenaltyAreaAttackers,  // >= 4 attackers in the penalty area -> goal kick
  kGoalkeeperContact,     // an attacker's square touching the goalkeeper's -> goal kick
  kCount
};
const char* CallRuleName(CallRule r);
// The rule that calls foul `k` (one rule per foul kind); kNone for kNone.
CallRule CallRuleOfFoul(FoulKind k);

struct Call {
  CallKind kind = CallKind::kNone;
  int team = -1;                    // scoring / offending / stalemate team, see CallKind
  FoulKind foul = FoulKind::kNone;  // for kFoul and kDisallowedGoal
  bool own_goal = false;            // kGoal: the scoring team did not touch the ball last
  Vec2 spot;  // kFreeBall: the ball's position when called (world frame)
  RestartKind restart = RestartKind::kNone;
  int restart_team = -1;  // team the restart favours (-1: nobody)
  // The rule that made the call; for kDisallowedGoal the foul's rule (why the goal did
  // not count), for kHalfTime / kFullTime the clock's.
  CallRule rule = CallRule::kNone;
};

}  // namespace pitchlab
