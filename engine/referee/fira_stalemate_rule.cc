#include "engine/referee/fira_stalemate_rule.h"

#include <stdexcept>
#include <string>

#include "engine/referee/rule_util.h"

namespace pitchlab {

FiraStalemateRule::FiraStalemateRule(const RefereeConfig& config)
    : time_(config.stalemate_time) {
  if (!(time_ > 0.0)) {
    throw std::invalid_argument("referee.stalemate_time must be > 0 (s), got " +
                                std::to_string(time_));
  }
}

std::optional<Call> FiraStalemateRule::Observe(const TickFacts& facts) {
  const Vec2 ball = facts.world->ball.pos;
  const std::size_t span = static_cast<std::size_t>(TicksFor(time_, facts.dt));
  kept_.push_back(ball);
  while (kept_.size() > span) kept_.pop_front();
  if (kept_.size() < span) return std::nullopt;
  // Newest first: while the ball moves, a far position is among the latest few.
  const double reach2 = kFiraStalemateReach * kFiraStalemateReach;
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
    const Vec2 d = *it - ball;
    if (d.x * d.x + d.y * d.y > reach2) return std::nullopt;
  }
  kept_.clear();
  Call call;
  call.kind = CallKind::kFreeBall;
  call.rule = CallRule::kStalemate;
  call.spot = ball;
  call.restart = RestartKind::kFreeBall;
  call.restart_team = -1;
  return call;
}

}  // namespace pitchlab
