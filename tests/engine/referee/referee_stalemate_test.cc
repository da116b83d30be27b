// StalemateRule: the ball still (moving <= stalemate_ball_step per tick) for
// stalemate_time seconds -> goal-area stalemate (goal kick) or free ball.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/referee/stalemate_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

TEST(StalemateRuleTest, DefaultTenSecondsAtSixtyHertzIsSixHundredTicks) {
  Scene s(0);
  StalemateRule rule(s.config.referee);
  s.SetBall({0.3, 0.2}, {0.3, 0.2});
  const TickFacts facts = s.Facts();
  for (int tick = 1; tick < 600; ++tick) {
    ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
  }
  EXPECT_EQ(rule.still_ticks(), 599);
  const auto call = rule.Observe(facts);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kFreeBall);
  EXPECT_EQ(call->team, -1);
  EXPECT_EQ(call->spot, (Vec2{0.3, 0.2}));
  EXPECT_EQ(call->restart, RestartKind::kFreeBall);
  EXPECT_EQ(call->restart_team, -1);
  EXPECT_EQ(rule.still_ticks(), 0);  // the run starts again after the call
}

TEST(StalemateRuleTest, TicksFollowTheDecisionRate) {
  Scene s(1);
  s.config.referee.stalemate_time = 0.5;
  s.config.decision_hz = 30.0;
  StalemateRule rule(s.config.referee);
  s.HoldBall();
  EXPECT_EQ(FirstCallTick(rule, s, 100), 15);
  s.config.decision_hz = 60.0;
  s.config.referee.stalemate_time = 0.1;  // 6 ticks; the rule reads dt from the facts
  StalemateRule rule60(s.config.referee);
  EXPECT_EQ(FirstCallTick(rule60, s, 100), 6);
}

TEST(StalemateRuleTest, StepLimitIsInclusive) {
  Scene s(0);
  s.config.referee.stalemate_ball_step = 0.0078125;  // 2^-7 m: exact arithmetic
  s.config.referee.stalemate_time = 0.1;             // 6 ticks
  StalemateRule rule(s.config.referee);
  s.SetBall({0.5, 0.25}, {0.5 - 0.0078125, 0.25});
  EXPECT_EQ(FirstCallTick(rule, s, 100), 6);
  StalemateRule moving(s.config.referee);
  s.SetBall({0.5, 0.25}, {0.5 - 0.0078125 - 1e-6, 0.25});
  EXPECT_EQ(FirstCallTick(moving, s, 100), 0);
}

TEST(StalemateRuleTest, AMovingTickRestartsTheCount) {
  Scene s(0);
  s.config.referee.stalemate_time = 0.1;
  StalemateRule rule(s.config.referee);
  s.SetBall({0.3, -0.2}, {0.3, -0.2});
  const TickFacts still = s.Facts();
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(rule.Observe(still).has_value());
  s.SetBall({0.3, -0.2}, {0.29, -0.2});
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  EXPECT_EQ(rule.still_ticks(), 0);
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(rule.Observe(still).has_value());
  EXPECT_TRUE(rule.Observe(still).has_value());
}

TEST(StalemateRuleTest, InAGoalAreaIsAGoalKickForItsOwner) {
  for (int half : {0, 1}) {
    Scene s(half);
    s.config.referee.stalemate_time = 0.1;
    StalemateRule rule(s.config.referee);
    const double hl = s.config.field.HalfLength();
    s.SetBall({-hl + 0.05, 0.2}, {-hl + 0.05, 0.2});  // goal area at -x
    const int owner = half == 0 ? kHome : kAway;
    ASSERT_EQ(FirstCallTick(rule, s, 5), 0);
    const auto call = rule.Observe(s.Facts());
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kGoalAreaStalemate);
    EXPECT_EQ(call->team, owner) << "half " << half;
    EXPECT_EQ(call->restart, RestartKind::kGoalKick);
    EXPECT_EQ(call->restart_team, owner);
  }
}

TEST(StalemateRuleTest, JustOutsideTheGoalAreaIsAFreeBall) {
  Scene s(0);
  s.config.referee.stalemate_time = 0.1;
  StalemateRule rule(s.config.referee);
  const double hl = s.config.field.HalfLength();
  const double y = 0.5 * s.config.field.goal_area_width + 0.001;
  s.SetBall({hl - 0.05, y}, {hl - 0.05, y});
  ASSERT_EQ(FirstCallTick(rule, s, 5), 0);
  const auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kFreeBall);
  EXPECT_EQ(call->spot, (Vec2{hl - 0.05, y}));
}

TEST(StalemateRuleTest, RejectsANonPositiveTime) {
  RefereeConfig config;
  config.stalemate_time = 0.0;
  EXPECT_THROW(StalemateRule{config}, std::invalid_argument);
  config.stalemate_time = 10.0;
  config.stalemate_ball_step = -0.001;
  EXPECT_THROW(StalemateRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
