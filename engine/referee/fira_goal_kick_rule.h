// The official referee's goal kick (referee.profile = fira; engine/referee/RULES.md,
// The fira profile): while the ball's centre is in a team's penalty area (the goal at
// +x's first, then the other's), the attacking team is penalised -- goal kick for the
// defenders -- when, on that tick:
//  1. one of its robots' squares touches the defenders' goalkeeper's (FiraSquaresTouch;
//     the keeper by FiraGoalkeepers; no keeper, no test): "attacker hit the goalie",
//     rule kGoalkeeperContact, foul kGoalkeeperCharge -- whoever moved into whom;
//  2. else 4 or more of its robots are in that penalty area: kPenaltyAreaAttackers
//     (counted as foul kGoalAreaAttackers: the statistics keep the laws' five foul
//     kinds, and both are attackers crowding the defenders' areas);
//  3. else 2 or more are in that goal area: kGoalAreaAttackers.
// Centres and areas as fira_areas.h. No persistence: the first tick calls it.
#pragma once

#include "engine/referee/fira_areas.h"
#include "engine/referee/rule.h"

namespace pitchlab {

class FiraGoalKickRule : public Rule {
 public:
  const char* Name() const override { return "fira_goal_kick"; }
  // Also updates the goalkeepers, every tick it is observed.
  std::optional<Call> Observe(const TickFacts& facts) override;
  // The goalkeepers are remembered across restarts, as the official referee does.
  void Reset() override {}

  const FiraGoalkeepers& goalkeepers() const { return keepers_; }

 private:
  FiraGoalkeepers keepers_;
};

}  // namespace pitchlab
