// Goal kick for the defending team: pushing or blocking the goalkeeper in its goal area
// (engine/referee/RULES.md, Goal kick). Team t charges in a tick when the opponents'
// goalkeeper (robot 0) is in its own goal area (over half its square inside) and
//  - directly: some robot of t touches it (TickFacts::goalkeeper_contacts), or
//  - through the ball: the ball is pressed between the goalkeeper and a robot of t --
//    its centre within RefereeConfig::charge_ball_distance of both robots' centres (the
//    ball at each one's body) and touching one of them in the tick -- and that is a
//    push: pressed on charge_squeeze_ticks consecutive ticks (a slow push), or pressed
//    while the keeper is moving back towards its goal line at charge_knock_speed or
//    more (rammed in). This is how an attacker pushes the keeper, and the goal, in (the
//    league's own example of a disallowed goal). Distances plus one touch, not "both
//    touch it in the tick": a squeezed ball bounces and touches the two bodies on
//    alternate ticks, so that test breaks a slow push into runs too short to call. A
//    shot the keeper saves, or a ball poked past it, is not a push: the press lasts a
//    tick or two and the keeper is not driven back.
// The press is counted wherever the keeper is, so a push that began just outside the goal
// area is a push on the first tick the keeper is in it.
// It is called after RefereeConfig::goalkeeper_charge_ticks consecutive such ticks; any
// such tick is a violation at once (Rule::ViolatingTeams), so a goal right after it is
// disallowed (engine/referee/referee.h). A touch outside the goal area is a fair
// challenge.
#pragma once

#include <array>

#include "engine/referee/persistent_foul_rule.h"
#include "engine/referee/referee_config.h"

namespace pitchlab {

class GoalkeeperChargeRule : public PersistentFoulRule {
 public:
  // Throws std::invalid_argument if goalkeeper_charge_ticks or charge_squeeze_ticks is
  // < 1, charge_ball_distance is not > 0 or charge_knock_speed is negative.
  explicit GoalkeeperChargeRule(const RefereeConfig& config);
  const char* Name() const override { return "goalkeeper_charge"; }
  void Reset() override;

 protected:
  bool Violates(const TickFacts& facts, int team) const override;

 private:
  double ball_distance_;  // RefereeConfig::charge_ball_distance (m)
  int squeeze_ticks_;     // RefereeConfig::charge_squeeze_ticks
  double knock_speed_;    // RefereeConfig::charge_knock_speed (m/s)
  // Consecutive ticks team t has pressed the ball on the opponents' goalkeeper. Kept
  // here, not in the base class's run: Violates() is called once per team and tick.
  mutable std::array<int, kTeams> squeeze_run_{0, 0};
};

}  // namespace pitchlab
