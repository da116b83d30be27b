// GoalAreaAttackersRule: more than one attacker in the opponents' goal area for
// area_persistence_ticks consecutive ticks -> goal kick for the defending team.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/referee/goal_area_attackers_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

TEST(GoalAreaAttackersRuleTest, TwoAttackersCalledExactlyAtThePersistenceTick) {
  for (int half : {0, 1}) {
    for (int team : {kHome, kAway}) {
      Scene s(half);
      const int n = s.config.referee.area_persistence_ticks;
      GoalAreaAttackersRule rule(s.config.referee);
      s.world.robots[team][3].pos = s.FromOpponentGoalLine(team, 0.07, 0.1);
      s.world.robots[team][4].pos = s.FromOpponentGoalLine(team, 0.07, -0.1);
      const TickFacts facts = s.Facts();
      for (int tick = 1; tick < n; ++tick) {
        ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
      }
      EXPECT_EQ(rule.ViolatingTeams(), 1u << team);
      const auto call = rule.Observe(facts);
      ASSERT_TRUE(call.has_value()) << "half " << half << " team " << team;
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, team);
      EXPECT_EQ(call->foul, FoulKind::kGoalAreaAttackers);
      EXPECT_EQ(call->restart, RestartKind::kGoalKick);
      EXPECT_EQ(call->restart_team, Opponent(team));
    }
  }
}

TEST(GoalAreaAttackersRuleTest, OneAttackerIsAllowed) {
  Scene s(1);
  GoalAreaAttackersRule rule(s.config.referee);
  s.world.robots[kHome][3].pos = s.FromOpponentGoalLine(kHome, 0.07, 0.1);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
}

TEST(GoalAreaAttackersRuleTest, TwoRobotsInTheirOwnGoalAreaAreNotAttackers) {
  Scene s(0);
  GoalAreaAttackersRule rule(s.config.referee);
  s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.07, 0.1);
  s.world.robots[kHome][1].pos = s.FromOwnGoalLine(kHome, 0.07, -0.1);
  EXPECT_EQ(FirstCallTick(rule, s, 100), 0);
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
}

TEST(GoalAreaAttackersRuleTest, LeavingOneTickBeforeTheWindowEscapesTheCall) {
  Scene s(0);
  GoalAreaAttackersRule rule(s.config.referee);
  const int n = s.config.referee.area_persistence_ticks;
  s.world.robots[kAway][3].pos = s.FromOpponentGoalLine(kAway, 0.07, 0.1);
  s.world.robots[kAway][4].pos = s.FromOpponentGoalLine(kAway, 0.07, -0.1);
  const TickFacts crowded = s.Facts();
  for (int tick = 1; tick < n; ++tick) ASSERT_FALSE(rule.Observe(crowded).has_value());
  // Robot 4 steps back until under half of it is inside.
  s.world.robots[kAway][4].pos =
      s.FromOpponentGoalLine(kAway, s.config.field.goal_area_depth + 0.001, -0.1);
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  EXPECT_EQ(rule.run(kAway), 0);
}

TEST(GoalAreaAttackersRuleTest, RejectsANonPositiveWindow) {
  RefereeConfig config;
  config.area_persistence_ticks = -1;
  EXPECT_THROW(GoalAreaAttackersRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
