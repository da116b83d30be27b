// Every call names the rule that made it (Call::rule, engine/referee/call.h): the
// names are the rules' Name() strings, and calls of one kind made by different rules
// (a stalemate free ball and a pinned ball) are told apart.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "engine/referee/goal_area_attackers_rule.h"
#include "engine/referee/goal_area_defenders_rule.h"
#include "engine/referee/goal_rule.h"
#include "engine/referee/goalkeeper_charge_rule.h"
#include "engine/referee/penalty_area_defenders_rule.h"
#include "engine/referee/referee.h"
#include "engine/referee/stalemate_rule.h"
#include "engine/referee/wall_pin_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::Scene;

std::optional<Call> Play(Referee& ref, Scene& s, int ticks) {
  std::optional<Call> call;
  for (int i = 0; i < ticks && !call; ++i) {
    ++s.world.tick;
    s.world.time = s.world.tick * s.config.Dt();
    call = ref.Observe(s.Facts());
  }
  return call;
}

TEST(CallRule, NamesAreTheRulesNamesAndDistinct) {
  const RefereeConfig rc;
  EXPECT_STREQ(CallRuleName(CallRule::kGoal), GoalRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kGoalAreaDefenders),
               GoalAreaDefendersRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kPenaltyAreaDefenders),
               PenaltyAreaDefendersRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kGoalAreaAttackers),
               GoalAreaAttackersRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kGoalkeeperCharge),
               GoalkeeperChargeRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kStalemate), StalemateRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kWallPin), WallPinRule(rc).Name());
  EXPECT_STREQ(CallRuleName(CallRule::kGoalkeeperHolding), "goalkeeper_holding");
  EXPECT_STREQ(CallRuleName(CallRule::kHalfTime), "half_time");
  EXPECT_STREQ(CallRuleName(CallRule::kFullTime), "full_time");
  std::set<std::string> names;
  for (int k = 0; k < static_cast<int>(CallRule::kCount); ++k) {
    names.insert(CallRuleName(static_cast<CallRule>(k)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(CallRule::kCount));
  EXPECT_EQ(names.count("unknown"), 0u);
  // Every foul has its rule.
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    EXPECT_NE(CallRuleOfFoul(static_cast<FoulKind>(k)), CallRule::kNone) << k;
    EXPECT_STREQ(CallRuleName(CallRuleOfFoul(static_cast<FoulKind>(k))),
                 FoulKindName(static_cast<FoulKind>(k)));
  }
}

TEST(CallRule, StalemateAndWallPinFreeBallsAreToldApart) {
  Scene still(0);
  Referee a(still.config);
  still.SetBall({-0.3, 0.6}, {-0.3, 0.6});
  const auto stalemate = Play(a, still, 600);
  ASSERT_TRUE(stalemate.has_value());
  EXPECT_EQ(stalemate->kind, CallKind::kFreeBall);
  EXPECT_EQ(stalemate->rule, CallRule::kStalemate);

  Scene pinned(0);
  Referee b(pinned.config);
  const Vec2 ball{0.2, pinned.config.field.HalfWidth() - 0.03};
  pinned.SetBall(ball, {ball.x, ball.y - 0.01});  // moving: not a stalemate
  pinned.ball_touch[kHome] = 1u << 2;
  const auto pin = Play(b, pinned, pinned.config.referee.wall_pin_ticks);
  ASSERT_TRUE(pin.has_value());
  EXPECT_EQ(pin->kind, CallKind::kFreeBall);
  EXPECT_EQ(pin->rule, CallRule::kWallPin);
  EXPECT_EQ(pin->restart, RestartKind::kFreeBall);
}

TEST(CallRule, GoalFoulAndDisallowedGoalNameTheirRules) {
  Scene s(0);
  Referee ref(s.config);
  s.world.robots[kHome][3].pos = s.FromOpponentGoalLine(kHome, 0.07, 0.12);
  s.world.robots[kHome][4].pos = s.FromOpponentGoalLine(kHome, 0.07, -0.12);
  const auto foul = Play(ref, s, s.config.referee.area_persistence_ticks);
  ASSERT_TRUE(foul.has_value());
  EXPECT_EQ(foul->kind, CallKind::kFoul);
  EXPECT_EQ(foul->rule, CallRule::kGoalAreaAttackers);
  // A goal right after the same violation is disallowed for it.
  const Vec2 in_goal = s.FromOpponentGoalLine(kHome, -0.05, 0.0);
  s.SetBall(in_goal, in_goal);
  const auto disallowed = Play(ref, s, 1);
  ASSERT_TRUE(disallowed.has_value());
  EXPECT_EQ(disallowed->kind, CallKind::kDisallowedGoal);
  EXPECT_EQ(disallowed->rule, CallRule::kGoalAreaAttackers);
  ref.Reset();
  s.Park();
  s.SetBall(in_goal, in_goal);
  const auto goal = Play(ref, s, 1);
  ASSERT_TRUE(goal.has_value());
  EXPECT_EQ(goal->kind, CallKind::kGoal);
  EXPECT_EQ(goal->rule, CallRule::kGoal);
}

}  // namespace
}  // namespace pitchlab
