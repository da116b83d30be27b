// Stalemate (engine/referee/RULES.md, Stalemate): the ball has been still for
// RefereeConfig::stalemate_time
// seconds. "Still" in a tick = it moved at most stalemate_ball_step metres since the
// previous tick (|pos - TickFacts::ball_prev|); the time is counted in ticks,
// round(stalemate_time / dt), and the call comes on the tick that completes the run.
//  - ball centre inside a goal area: kGoalAreaStalemate, team = the owner of that goal
//    area, restart = goal kick for it -- unless the owner's goalkeeper holds the ball
//    (GoalkeeperHoldsBall, engine/referee/goalkeeper_holding_rule.h): then the call is
//    held back (the run is kept) and the goalkeeper-holding rule calls the penalty kick
//    once the hold has lasted its time; if the keeper lets go first, the stalemate is
//    called on the next still tick;
//  - elsewhere: kFreeBall with spot = the ball's position (the restart uses that
//    quarter's free-ball spot), restart = free ball for nobody (restart_team -1).
// The run starts again after a call.
#pragma once

#include <cstdint>

#include "engine/referee/referee_config.h"
#include "engine/referee/rule.h"

namespace pitchlab {

class StalemateRule : public Rule {
 public:
  // Throws std::invalid_argument unless stalemate_time > 0 and stalemate_ball_step >= 0.
  explicit StalemateRule(const RefereeConfig& config);
  const char* Name() const override { return "stalemate"; }
  std::optional<Call> Observe(const TickFacts& facts) override;
  void Reset() override { still_ticks_ = 0; }

  std::int64_t still_ticks() const { return still_ticks_; }

 private:
  double ball_step_;
  double time_;
  double hold_distance_;  // RefereeConfig::goalkeeper_hold_distance (m)
  std::int64_t still_ticks_ = 0;
};

}  // namespace pitchlab
