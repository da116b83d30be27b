// PenaltyAreaDefendersRule: more than three defenders in their own penalty area for
// area_persistence_ticks consecutive ticks -> penalty kick.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/referee/penalty_area_defenders_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

// `count` robots of `team` (robots 1..count) in its penalty area, outside the goal area.
void CrowdPenaltyArea(Scene& s, int team, int count) {
  const double ys[4] = {-0.3, -0.1, 0.1, 0.3};
  for (int i = 0; i < count; ++i) {
    s.world.robots[team][i + 1].pos = s.FromOwnGoalLine(team, 0.25, ys[i]);
  }
}

TEST(PenaltyAreaDefendersRuleTest, FourDefendersCalledExactlyAtThePersistenceTick) {
  for (int half : {0, 1}) {
    for (int team : {kHome, kAway}) {
      Scene s(half);
      const int n = s.config.referee.area_persistence_ticks;
      ASSERT_GT(n, 1);
      PenaltyAreaDefendersRule rule(s.config.referee);
      CrowdPenaltyArea(s, team, 4);
      const TickFacts facts = s.Facts();
      for (int tick = 1; tick < n; ++tick) {
        ASSERT_FALSE(rule.Observe(facts).has_value()) << "tick " << tick;
        EXPECT_EQ(rule.ViolatingTeams(), 1u << team);  // violating, not yet called
      }
      const auto call = rule.Observe(facts);
      ASSERT_TRUE(call.has_value()) << "half " << half << " team " << team;
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, team);
      EXPECT_EQ(call->foul, FoulKind::kPenaltyAreaDefenders);
      EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
      EXPECT_EQ(call->restart_team, Opponent(team));
    }
  }
}

TEST(PenaltyAreaDefendersRuleTest, ThreeDefendersAndTheGoalkeeperOutsideAreAllowed) {
  Scene s(0);
  PenaltyAreaDefendersRule rule(s.config.referee);
  CrowdPenaltyArea(s, kHome, 3);
  EXPECT_EQ(FirstCallTick(rule, s, 200), 0);
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
  // The goalkeeper makes the fourth.
  s.world.robots[kHome][0].pos = s.FromOwnGoalLine(kHome, 0.05, 0.0);
  EXPECT_EQ(FirstCallTick(rule, s, 200), s.config.referee.area_persistence_ticks);
}

TEST(PenaltyAreaDefendersRuleTest, AnInterruptionRestartsTheWindow) {
  Scene s(1);
  s.config.referee.area_persistence_ticks = 5;
  PenaltyAreaDefendersRule rule(s.config.referee);
  CrowdPenaltyArea(s, kAway, 4);
  const TickFacts crowded = s.Facts();
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(rule.Observe(crowded).has_value());
  EXPECT_EQ(rule.run(kAway), 4);
  Scene quiet(1);
  EXPECT_FALSE(rule.Observe(quiet.Facts()).has_value());
  EXPECT_EQ(rule.run(kAway), 0);
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(rule.Observe(crowded).has_value());
  EXPECT_TRUE(rule.Observe(crowded).has_value());
  // The run starts again after the call.
  EXPECT_EQ(rule.run(kAway), 0);
}

TEST(PenaltyAreaDefendersRuleTest, ResetForgetsTheRun) {
  Scene s(0);
  PenaltyAreaDefendersRule rule(s.config.referee);
  CrowdPenaltyArea(s, kHome, 4);
  const int n = s.config.referee.area_persistence_ticks;
  for (int i = 1; i < n; ++i) rule.Observe(s.Facts());
  rule.Reset();
  EXPECT_EQ(rule.ViolatingTeams(), 0u);
  EXPECT_EQ(FirstCallTick(rule, s, 2 * n), n);
}

TEST(PenaltyAreaDefendersRuleTest, BothTeamsAtOnceHomeIsCalledFirst) {
  Scene s(0);
  s.config.referee.area_persistence_ticks = 2;
  PenaltyAreaDefendersRule rule(s.config.referee);
  CrowdPenaltyArea(s, kHome, 4);
  CrowdPenaltyArea(s, kAway, 4);
  const TickFacts facts = s.Facts();
  EXPECT_FALSE(rule.Observe(facts).has_value());
  EXPECT_EQ(rule.ViolatingTeams(), 0b11u);
  auto call = rule.Observe(facts);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kHome);
  call = rule.Observe(facts);  // away's window completed too and is still pending
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kAway);
}

TEST(PenaltyAreaDefendersRuleTest, RejectsANonPositiveWindow) {
  RefereeConfig config;
  config.area_persistence_ticks = 0;
  EXPECT_THROW(PenaltyAreaDefendersRule{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
