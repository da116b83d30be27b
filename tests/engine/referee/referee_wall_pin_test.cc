// WallPinRule: the ball within wall_pin_distance of a wall with a robot touching it,
// for wall_pin_ticks consecutive ticks -> free ball.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/referee/wall_pin_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

TEST(WallPinRuleTest, PinnedAgainstTheSideWallIsCalledAtTheTickLimit) {
  for (int half : {0, 1}) {
    Scene s(half);
    const int n = s.config.referee.wall_pin_ticks;
    WallPinRule rule(s.config.referee);
    const double hw = s.config.field.HalfWidth();
    s.SetBall({0.4, hw - 0.03}, {0.4, hw - 0.03});
    s.ball_touch[kAway] = 1u << 2;
    const TickFacts facts = s.Facts();
    for (int tick = 1; tick < n; ++tick) {
      ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
    }
    const auto call = rule.Observe(facts);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kFreeBall);
    EXPECT_EQ(call->spot, (Vec2{0.4, hw - 0.03}));
    EXPECT_EQ(call->restart, RestartKind::kFreeBall);
    EXPECT_EQ(call->restart_team, -1);
  }
}

TEST(WallPinRuleTest, DistanceLimitIsInclusive) {
  Scene s(0);
  s.config.referee.wall_pin_distance = 0.0625;  // exact in binary
  s.config.referee.wall_pin_ticks = 3;
  const double hw = s.config.field.HalfWidth();
  s.ball_touch[kHome] = 1u;
  WallPinRule at_limit(s.config.referee);
  s.SetBall({0.0, -(hw - 0.0625)}, {0.0, -(hw - 0.0625)});
  EXPECT_EQ(WallPinRule::WallDistance(s.config.field, s.world.ball.pos), 0.0625);
  EXPECT_EQ(FirstCallTick(at_limit, s, 10), 3);
  WallPinRule beyond(s.config.referee);
  s.SetBall({0.0, -(hw - 0.0626)}, {0.0, -(hw - 0.0626)});
  EXPECT_EQ(FirstCallTick(beyond, s, 10), 0);
}

TEST(WallPinRuleTest, NoTouchNoPin) {
  Scene s(0);
  WallPinRule rule(s.config.referee);
  const double hw = s.config.field.HalfWidth();
  s.SetBall({0.4, hw - 0.03}, {0.4, hw - 0.03});
  EXPECT_EQ(FirstCallTick(rule, s, 200), 0);
}

TEST(WallPinRuleTest, EndWallCountsButTheGoalMouthIsOpen) {
  Scene s(1);
  s.config.referee.wall_pin_ticks = 4;
  const double hl = s.config.field.HalfLength();
  const double hg = s.config.field.HalfGoalWidth();
  s.ball_touch[kHome] = 1u << 1;
  WallPinRule end_wall(s.config.referee);
  s.SetBall({hl - 0.03, hg + 0.05}, {hl - 0.03, hg + 0.05});
  EXPECT_EQ(FirstCallTick(end_wall, s, 10), 4);
  WallPinRule mouth(s.config.referee);
  s.SetBall({-(hl - 0.03), 0.0}, {-(hl - 0.03), 0.0});
  EXPECT_EQ(FirstCallTick(mouth, s, 10), 0);
}

TEST(WallPinRuleTest, CornerTriangleFaceCounts) {
  Scene s(0);
  const FieldGeometry& f = s.config.field;
  // A ball resting on the corner triangle's face at (+x, +y): its centre is one ball
  // radius inside the face, along the face's normal.
  const double r = s.config.ball.radius;
  const double along = 0.5 * f.corner_triangle + r / std::sqrt(2.0);
  const Vec2 ball{f.HalfLength() - along, f.HalfWidth() - along};
  EXPECT_NEAR(WallPinRule::WallDistance(f, ball), r, 1e-12);
  // At the centre the nearest wall is a side wall.
  EXPECT_NEAR(WallPinRule::WallDistance(f, {0.0, 0.0}), f.HalfWidth(), 1e-12);
}

TEST(WallPinRuleTest, LettingGoRestartsTheCount) {
  Scene s(0);
  s.config.referee.wall_pin_ticks = 5;
  WallPinRule rule(s.config.referee);
  const double hw = s.config.field.HalfWidth();
  s.SetBall({-0.4, hw - 0.03}, {-0.4, hw - 0.03});
  s.ball_touch[kHome] = 1u;
  const TickFacts pinned = s.Facts();
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(rule.Observe(pinned).has_value());
  s.ball_touch = {0, 0};
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  EXPECT_EQ(rule.pinned_ticks(), 0);
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(rule.Observe(pinned).has_value());
  EXPECT_TRUE(rule.Observe(pinned).has_value());
}

TEST(WallPinRuleTest, RejectsBadConfig) {
  RefereeConfig config;
  config.wall_pin_ticks = 0;
  EXPECT_THROW(WallPinRule{config}, std::invalid_argument);
  config.wall_pin_ticks = 50;
  config.wall_pin_distance = -0.1;
  EXPECT_THROW(WallPinRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
