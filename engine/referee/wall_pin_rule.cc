#include "engine/referee/wall_pin_rule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/referee/rule_util.h"

namespace pitchlab {

WallPinRule::WallPinRule(const RefereeConfig& config)
    : distance_(config.wall_pin_distance), ticks_(config.wall_pin_ticks) {
  RequireAtLeastOne("wall_pin_ticks", ticks_);
  if (!(distance_ >= 0.0)) {
    throw std::invalid_argument("referee.wall_pin_distance must be >= 0 (m), got " +
                                std::to_string(distance_));
  }
}

double WallPinRule::WallDistance(const FieldGeometry& field, Vec2 ball) {
  const double to_side = field.HalfWidth() - std::abs(ball.y);
  const double to_end = field.HalfLength() - std::abs(ball.x);
  double d = to_side;
  if (std::abs(ball.y) > field.HalfGoalWidth()) d = std::min(d, to_end);
  // The corner triangle's face is the line to_end + to_side = corner_triangle.
  const double to_corner = (to_end + to_side - field.corner_triangle) / std::sqrt(2.0);
  return std::min(d, to_corner);
}

std::optional<Call> WallPinRule::Observe(const TickFacts& facts) {
  const Vec2 ball = facts.world->ball.pos;
  const bool touched = (facts.ball_touch[0] | facts.ball_touch[1]) != 0;
  if (touched && WallDistance(*facts.field, ball) <= distance_) {
    ++pinned_ticks_;
  } else {
    pinned_ticks_ = 0;
  }
  if (pinned_ticks_ < ticks_) return std::nullopt;
  pinned_ticks_ = 0;
  Call call;
  call.kind = CallKind::kFreeBall;
  call.spot = ball;
  call.restart = RestartKind::kFreeBall;
  call.restart_team = -1;
  call.rule = CallRule::kWallPin;
  return call;
}

}  // namespace pitchlab
