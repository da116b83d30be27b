// Goal kick for the defending team: pushing or blocking the goalkeeper in its goal area
// (engine/referee/RULES.md, Goal kick). Team t charges in a tick when the opponents'
// goalkeeper (robot 0) is in its own goal area (over half its square inside) and
//  - directly: some robot of t touches it (TickFacts::goalkeeper_contacts), or
//  - through the ball: the ball is pressed between the goalkeeper and a robot of t --
//    its centre within RefereeConfig::charge_ball_distance of both robots' centres (the
//    ball at each one's body) and touching one of them in the tick -- which is how an
//    attacker pushes the keeper, and the goal, in (the league's own example of a
//    disallowed goal). Distances plus one touch, not "both touch it in the tick": a
//    ball squeezed between two bodies bounces and touches them on alternate ticks, so
//    that test breaks a slow push into runs too short to call; a ball merely lying
//    between two robots standing still touches neither. A shot the keeper saves is not
//    this: the shooter is not at the ball when it reaches the keeper.
// It is called after RefereeConfig::goalkeeper_charge_ticks consecutive such ticks; any
// such tick is a violation at once (Rule::ViolatingTeams), so a goal right after it is
// disallowed (engine/referee/referee.h). A touch outside the goal area is a fair
// challenge.
#pragma once

#include "engine/referee/persistent_foul_rule.h"
#include "engine/referee/referee_config.h"

namespace pitchlab {

class GoalkeeperChargeRule : public PersistentFoulRule {
 public:
  // Throws std::invalid_argument if goalkeeper_charge_ticks < 1 or charge_ball_distance
  // is not > 0.
  explicit GoalkeeperChargeRule(const RefereeConfig& config);
  const char* Name() const override { return "goalkeeper_charge"; }

 protected:
  bool Violates(const TickFacts& facts, int team) const override;

 private:
  double ball_distance_;  // RefereeConfig::charge_ball_distance (m)
};

}  // namespace pitchlab
