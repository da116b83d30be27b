// Penalty kick for the opponents: the goalkeeper holds the ball in its own goal area
// for more than RefereeConfig::goalkeeper_hold_time (10 s; engine/referee/RULES.md,
// Penalty kick). The goalkeeper (robot 0) of team t "holds" the ball in a tick when the
// ball's centre is inside t's own goal area and within
// RefereeConfig::goalkeeper_hold_distance of the goalkeeper's centre (the ball at its
// body: touching or a couple of centimetres off), whether the ball is still or being
// moved about. Counted in consecutive ticks; the call comes on the first tick the hold
// has lasted longer than the hold time, i.e. after round(hold_time / dt) + 1 ticks
// (601 at 60 Hz).
//
// A ball held still by its goalkeeper in its goal area is this foul (a penalty for the
// opponents), not a goal-area stalemate (a goal kick for the keeper's own team): the
// stalemate rule holds its goal-area call back while the area's goalkeeper holds the
// ball (GoalkeeperHoldsBall below), and this rule comes first in the referee's order.
// Unlike the other fouls it is no violation until it is called: holding for less than the
// hold time is allowed, so it never disallows a goal (ViolatingTeams() stays 0).
#pragma once

#include <array>
#include <cstdint>

#include "engine/referee/referee_config.h"
#include "engine/referee/rule.h"

namespace pitchlab {

// True when `team`'s goalkeeper holds the ball in this tick: the ball's centre inside
// `team`'s own goal area and within `hold_distance` (m) of the goalkeeper's centre.
bool GoalkeeperHoldsBall(const TickFacts& facts, int team, double hold_distance);

class GoalkeeperHoldingRule : public Rule {
 public:
  // Throws std::invalid_argument unless goalkeeper_hold_time > 0 and
  // goalkeeper_hold_distance > 0 (both finite).
  explicit GoalkeeperHoldingRule(const RefereeConfig& config);
  const char* Name() const override { return "goalkeeper_holding"; }
  std::optional<Call> Observe(const TickFacts& facts) override;
  void Reset() override { held_ticks_ = {0, 0}; }

  // Consecutive ticks team t's goalkeeper has held the ball so far.
  std::int64_t held_ticks(int team) const { return held_ticks_[team]; }

 private:
  double hold_time_;
  double hold_distance_;
  std::array<std::int64_t, kTeams> held_ticks_{0, 0};
};

}  // namespace pitchlab
