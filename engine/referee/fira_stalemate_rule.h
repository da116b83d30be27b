// The official referee's stalemate (referee.profile = fira; engine/referee/RULES.md, The
// fira profile; fira-simurosot/Referee's BallQueue): the ball's positions of the last
// stalemate_time seconds (10 s: round(10 / dt) ticks, the tick's own included) are
// kept; once that many are kept and every one lies within kFiraStalemateReach of the
// ball's position now, the call is a free ball in the quarter holding the ball --
// anywhere, goal areas included, no goal kick -- and the positions are forgotten. The
// call: kFreeBall, spot = the ball's position, restart free ball (restart_team -1; the
// official "free kick" of that quarter, whose team only places first).
#pragma once

#include <cstdint>
#include <deque>

#include "engine/referee/referee_config.h"
#include "engine/referee/rule.h"
#include "engine/vec2.h"

namespace pitchlab {

// 1.5 official robot lengths (1.5 x 7.87 cm): how near every kept position must be (m).
inline constexpr double kFiraStalemateReach = 1.5 * 0.0787;

class FiraStalemateRule : public Rule {
 public:
  // Throws std::invalid_argument unless stalemate_time > 0.
  explicit FiraStalemateRule(const RefereeConfig& config);
  const char* Name() const override { return "fira_stalemate"; }
  std::optional<Call> Observe(const TickFacts& facts) override;
  void Reset() override { kept_.clear(); }

  std::size_t kept() const { return kept_.size(); }

 private:
  double time_;  // (s)
  std::deque<Vec2> kept_;
};

}  // namespace pitchlab
