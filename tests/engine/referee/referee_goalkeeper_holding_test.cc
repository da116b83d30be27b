// GoalkeeperHoldingRule: the goalkeeper holding the ball in its own goal area for more
// than goalkeeper_hold_time -> penalty kick for the opponents.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/referee/goalkeeper_holding_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

// `team`'s goalkeeper `depth` m in front of its goal line with the ball `gap` m in front
// of it, both at y = 0.1.
void Hold(Scene& s, int team, double depth, double gap) {
  s.world.robots[team][0].pos = s.FromOwnGoalLine(team, depth, 0.1);
  const Vec2 ball = s.FromOwnGoalLine(team, depth + gap, 0.1);
  s.SetBall(ball, ball);
}

TEST(GoalkeeperHoldingRuleTest, CalledOnTheFirstTickBeyondTheHoldTimeInBothHalves) {
  for (int half : {0, 1}) {
    for (int team : {kHome, kAway}) {
      Scene s(half);
      GoalkeeperHoldingRule rule(s.config.referee);
      Hold(s, team, 0.04, 0.06);
      const TickFacts facts = s.Facts();
      const int limit = 601;  // more than 10 s at 60 Hz
      for (int tick = 1; tick < limit; ++tick) {
        ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
      }
      EXPECT_EQ(rule.ViolatingTeams(), 0u);  // holding is allowed until it is called
      const auto call = rule.Observe(facts);
      ASSERT_TRUE(call.has_value()) << "half " << half << " team " << team;
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, team);
      EXPECT_EQ(call->foul, FoulKind::kGoalkeeperHolding);
      EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
      EXPECT_EQ(call->restart_team, Opponent(team));
    }
  }
}

TEST(GoalkeeperHoldingRuleTest, AMovingBallAtTheKeeperIsHeldToo) {
  Scene s(0);
  GoalkeeperHoldingRule rule(s.config.referee);
  const TickFacts facts = s.Facts();
  for (int tick = 1; tick <= 601; ++tick) {
    // The keeper walks the ball along its goal line, 1 cm a tick, back and forth.
    const double y = 0.1 * ((tick / 20) % 2 == 0 ? 1 : -1) + 0.0005 * (tick % 20);
    s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.04, y);
    s.world.ball.pos = s.FromOwnGoalLine(kHome, 0.10, y);
    const auto call = rule.Observe(facts);
    ASSERT_EQ(call.has_value(), tick == 601) << "tick " << tick;
  }
}

TEST(GoalkeeperHoldingRuleTest, LettingGoOrTheBallOutsideTheAreaIsNoHold) {
  Scene s(1);
  GoalkeeperHoldingRule rule(s.config.referee);
  Hold(s, kAway, 0.04, 0.09);  // ball 9 cm off: beyond the hold distance (8 cm)
  EXPECT_EQ(FirstCallTick(rule, s, 700), 0);
  Hold(s, kAway, 0.15, 0.06);  // ball 0.21 m from the line: outside the goal area
  EXPECT_EQ(FirstCallTick(rule, s, 700), 0);
  // An interrupted hold starts again.
  Hold(s, kAway, 0.04, 0.06);
  EXPECT_EQ(FirstCallTick(rule, s, 400), 0);
  Hold(s, kAway, 0.04, 0.2);
  EXPECT_EQ(FirstCallTick(rule, s, 1), 0);
  Hold(s, kAway, 0.04, 0.06);
  EXPECT_EQ(FirstCallTick(rule, s, 700), 601);
}

TEST(GoalkeeperHoldingRuleTest, RejectsNonPositiveTimesAndDistances) {
  RefereeConfig config;
  config.goalkeeper_hold_time = 0.0;
  EXPECT_THROW(GoalkeeperHoldingRule{config}, std::invalid_argument);
  config = {};
  config.goalkeeper_hold_distance = -0.1;
  EXPECT_THROW(GoalkeeperHoldingRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
