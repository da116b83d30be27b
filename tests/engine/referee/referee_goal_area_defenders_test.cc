// GoalAreaDefendersRule: more than one defender in its own goal area -> penalty kick,
// called at once.
#include <gtest/gtest.h>

#include "engine/referee/goal_area_defenders_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

TEST(GoalAreaDefendersRuleTest, TwoDefendersAreCalledAtOnceInBothHalves) {
  for (int half : {0, 1}) {
    for (int team : {kHome, kAway}) {
      Scene s(half);
      GoalAreaDefendersRule rule(s.config.referee);
      s.world.robots[team][0].pos = s.FromOwnGoalLine(team, 0.07, 0.0);
      s.world.robots[team][3].pos = s.FromOwnGoalLine(team, 0.07, 0.15);
      const auto call = rule.Observe(s.Facts());
      ASSERT_TRUE(call.has_value()) << "half " << half << " team " << team;
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, team);
      EXPECT_EQ(call->foul, FoulKind::kGoalAreaDefenders);
      EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
      EXPECT_EQ(call->restart_team, Opponent(team));
      EXPECT_EQ(rule.ViolatingTeams(), 1u << team);
    }
  }
}

TEST(GoalAreaDefendersRuleTest, OneDefenderIsAllowed) {
  Scene s(0);
  GoalAreaDefendersRule rule(s.config.referee);
  s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.07, 0.0);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
}

TEST(GoalAreaDefendersRuleTest, UnderHalfInsideIsNotIn) {
  Scene s(0);
  GoalAreaDefendersRule rule(s.config.referee);
  const double depth = s.config.field.goal_area_depth;
  s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.07, 0.0);
  // Centre a millimetre outside the goal area's front line: under half inside.
  s.world.robots[kHome][1].pos = s.FromOwnGoalLine(kHome, depth + 0.001, 0.0);
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  // A millimetre further in: over half inside.
  s.world.robots[kHome][1].pos = s.FromOwnGoalLine(kHome, depth - 0.001, 0.0);
  EXPECT_TRUE(rule.Observe(s.Facts()).has_value());
}

TEST(GoalAreaDefendersRuleTest, AttackersInTheAreaAreNotDefenders) {
  Scene s(1);
  GoalAreaDefendersRule rule(s.config.referee);
  // Home's goalkeeper and two away attackers in home's goal area.
  s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.07, 0.0);
  s.world.robots[kAway][1].pos = s.FromOwnGoalLine(kHome, 0.07, 0.12);
  s.world.robots[kAway][2].pos = s.FromOwnGoalLine(kHome, 0.07, -0.12);
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
}

TEST(GoalAreaDefendersRuleTest, CalledEveryTickWhileItLasts) {
  Scene s(0);
  GoalAreaDefendersRule rule(s.config.referee);
  s.world.robots[kAway][0].pos = s.FromOwnGoalLine(kAway, 0.07, 0.0);
  s.world.robots[kAway][1].pos = s.FromOwnGoalLine(kAway, 0.07, 0.15);
  const TickFacts facts = s.Facts();
  for (int tick = 0; tick < 3; ++tick) EXPECT_TRUE(rule.Observe(facts).has_value());
  EXPECT_EQ(rule.ViolationCall(kAway).foul, FoulKind::kGoalAreaDefenders);
  EXPECT_EQ(rule.ViolationCall(kAway).restart_team, kHome);
}

}  // namespace
}  // namespace pitchlab
