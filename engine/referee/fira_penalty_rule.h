// The official referee's penalty kick (referee.profile = fira; engine/referee/RULES.md,
// The fira profile): while the ball is in a team's half -- the half the goal at +x is
// in when the ball's x > 0, the other one otherwise (x = 0 included) -- that team is
// penalised when 4 or more of its robots are in its penalty area, or else 2 or more in
// its goal area (centres; areas to the back of the goal: fira_areas.h). On the tick it
// happens, no persistence. The call: kFoul by that team, foul kPenaltyAreaDefenders or
// kGoalAreaDefenders, penalty kick for the other team. Only the team whose half holds
// the ball is looked at.
#pragma once

#include "engine/referee/rule.h"

namespace pitchlab {

class FiraPenaltyRule : public Rule {
 public:
  const char* Name() const override { return "fira_penalty"; }
  std::optional<Call> Observe(const TickFacts& facts) override;
  void Reset() override {}
};

}  // namespace pitchlab
