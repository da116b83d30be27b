// GoalkeeperChargeRule: an attacker touching the goalkeeper while the goalkeeper is in
// its own goal area, directly or through the ball, for goalkeeper_charge_ticks
// consecutive ticks -> goal kick.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/referee/goalkeeper_charge_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

// `keeper_team`'s goalkeeper `depth` m in front of its goal line, touched by the
// opponents' robot 2.
void Charge(Scene& s, int keeper_team, double depth) {
  s.world.robots[keeper_team][0].pos = s.FromOwnGoalLine(keeper_team, depth, 0.0);
  s.world.robots[Opponent(keeper_team)][2].pos =
      s.FromOwnGoalLine(keeper_team, depth + 0.076, 0.0);
  s.goalkeeper_contacts[keeper_team] = 1u << 2;
}

TEST(GoalkeeperChargeRuleTest, CalledExactlyAtTheChargeTickInBothHalves) {
  for (int half : {0, 1}) {
    for (int keeper_team : {kHome, kAway}) {
      Scene s(half);
      const int n = s.config.referee.goalkeeper_charge_ticks;
      ASSERT_GT(n, 1);
      GoalkeeperChargeRule rule(s.config.referee);
      Charge(s, keeper_team, 0.05);
      const TickFacts facts = s.Facts();
      for (int tick = 1; tick < n; ++tick) {
        ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
      }
      const int charger = Opponent(keeper_team);
      EXPECT_EQ(rule.ViolatingTeams(), 1u << charger);
      const auto call = rule.Observe(facts);
      ASSERT_TRUE(call.has_value()) << "half " << half << " keeper " << keeper_team;
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, charger);
      EXPECT_EQ(call->foul, FoulKind::kGoalkeeperCharge);
      EXPECT_EQ(call->restart, RestartKind::kGoalKick);
      EXPECT_EQ(call->restart_team, keeper_team);
    }
  }
}

TEST(GoalkeeperChargeRuleTest, ContactOutsideTheGoalAreaIsFair) {
  Scene s(0);
  GoalkeeperChargeRule rule(s.config.referee);
  Charge(s, kHome, 0.30);  // goalkeeper out in its penalty area
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
}

TEST(GoalkeeperChargeRuleTest, NoContactNoFoul) {
  Scene s(1);
  GoalkeeperChargeRule rule(s.config.referee);
  Charge(s, kAway, 0.05);
  s.goalkeeper_contacts = {0, 0};
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  // Contact on the other goalkeeper (out of its area) does not count against this one.
  s.goalkeeper_contacts[kHome] = 1u << 1;
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
}

TEST(GoalkeeperChargeRuleTest, BrokenContactRestartsTheCount) {
  Scene s(0);
  GoalkeeperChargeRule rule(s.config.referee);
  const int n = s.config.referee.goalkeeper_charge_ticks;
  Charge(s, kAway, 0.05);
  const TickFacts pushing = s.Facts();
  for (int tick = 1; tick < n; ++tick) ASSERT_FALSE(rule.Observe(pushing).has_value());
  s.goalkeeper_contacts = {0, 0};
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  for (int tick = 1; tick < n; ++tick) ASSERT_FALSE(rule.Observe(pushing).has_value());
  EXPECT_TRUE(rule.Observe(pushing).has_value());
}

// `keeper_team`'s goalkeeper `depth` m in front of its goal line with the ball just in
// front of it, the ball touched by both the keeper and the opponents' robot 3 (no
// robot-on-robot contact): the attacker pushes the keeper through the ball.
void ChargeThroughTheBall(Scene& s, int keeper_team, double depth) {
  const int attacker = Opponent(keeper_team);
  s.world.robots[keeper_team][0].pos = s.FromOwnGoalLine(keeper_team, depth, 0.0);
  const Vec2 ball = s.FromOwnGoalLine(keeper_team, depth + 0.059, 0.0);
  s.SetBall(ball, ball);
  s.world.robots[attacker][3].pos = s.FromOwnGoalLine(keeper_team, depth + 0.118, 0.0);
  s.ball_touch[keeper_team] = 1u;  // the goalkeeper
  s.ball_touch[attacker] = 1u << 3;
  s.goalkeeper_contacts = {0, 0};
}

TEST(GoalkeeperChargeRuleTest, PushingTheGoalkeeperThroughTheBallIsACharge) {
  for (int half : {0, 1}) {
    for (int keeper_team : {kHome, kAway}) {
      Scene s(half);
      GoalkeeperChargeRule rule(s.config.referee);
      ChargeThroughTheBall(s, keeper_team, 0.05);
      const int charger = Opponent(keeper_team);
      // A push from the squeeze's charge_squeeze_ticks-th tick; called
      // goalkeeper_charge_ticks later.
      const int squeeze = s.config.referee.charge_squeeze_ticks;
      EXPECT_EQ(FirstCallTick(rule, s, 100),
                squeeze - 1 + s.config.referee.goalkeeper_charge_ticks);
      rule.Reset();
      for (int tick = 1; tick <= squeeze; ++tick) {
        EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
        EXPECT_EQ(rule.ViolatingTeams(), tick < squeeze ? 0u : 1u << charger)
            << "half " << half << " keeper " << keeper_team << " tick " << tick;
      }
      // Rammed: pressed while the keeper is driven back is a push at once.
      rule.Reset();
      const int back = OwnGoalSign(keeper_team, half);
      s.world.robots[keeper_team][0].vel = {0.5 * back, 0.0};
      EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
      EXPECT_EQ(rule.ViolatingTeams(), 1u << charger);
      s.world.robots[keeper_team][0].vel = {0.0, 1.0};  // shuttling across: no push yet
      rule.Reset();
      EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
      EXPECT_EQ(rule.ViolatingTeams(), 0u);
      s.world.robots[keeper_team][0].vel = {};
    }
  }
}

TEST(GoalkeeperChargeRuleTest, ASaveOrAFieldPlayerAtTheBallIsNoChargeThroughTheBall) {
  Scene s(0);
  GoalkeeperChargeRule rule(s.config.referee);
  ChargeThroughTheBall(s, kAway, 0.05);
  // The shooter 0.2 m back: the keeper saves, nobody presses the ball on it.
  s.world.robots[kHome][3].pos = s.FromOwnGoalLine(kAway, 0.05 + 0.059 + 0.2, 0.0);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
  // A defender, not the goalkeeper, has the ball pressed on it.
  ChargeThroughTheBall(s, kAway, 0.05);
  s.world.robots[kAway][2].pos = s.world.robots[kAway][0].pos;
  s.world.robots[kAway][0].pos = s.FromOwnGoalLine(kAway, 0.05, 0.2);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  // The goalkeeper out of its goal area.
  s.Park();
  ChargeThroughTheBall(s, kAway, 0.30);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
}

TEST(GoalkeeperChargeRuleTest, RejectsANonPositiveBallDistance) {
  RefereeConfig config;
  config.charge_ball_distance = 0.0;
  EXPECT_THROW(GoalkeeperChargeRule{config}, std::invalid_argument);
}

TEST(GoalkeeperChargeRuleTest, RejectsANonPositiveCount) {
  RefereeConfig config;
  config.goalkeeper_charge_ticks = 0;
  EXPECT_THROW(GoalkeeperChargeRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
