// GoalRule: the whole ball over the goal line between the posts, credited to the team
// attacking that goal; own goal when the conceding team touched last.
#include <gtest/gtest.h>

#include "engine/referee/goal_rule.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::Scene;

class GoalRuleTest : public ::testing::Test {
 protected:
  RefereeConfig config_;
};

TEST_F(GoalRuleTest, WholeBallOverTheLineIsAGoal) {
  Scene s(0);
  GoalRule rule(config_);
  const double hl = s.config.field.HalfLength();
  const double r = s.config.ball.radius;
  // First half: away defends +x. Ball centre exactly one radius behind the line.
  s.SetBall({hl + r, 0.05}, {hl, 0.05});
  const auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kGoal);
  EXPECT_EQ(call->team, kHome);
  EXPECT_FALSE(call->own_goal);
  EXPECT_EQ(call->restart, RestartKind::kKickOff);
  EXPECT_EQ(call->restart_team, kAway);
}

TEST_F(GoalRuleTest, BallOnTheLineIsNoGoal) {
  Scene s(0);
  GoalRule rule(config_);
  const double hl = s.config.field.HalfLength();
  const double r = s.config.ball.radius;
  s.SetBall({hl + r - 1e-6, 0.0}, {hl, 0.0});  // a sliver still over the line
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  s.SetBall({-(hl + r - 1e-6), 0.0}, {-hl, 0.0});
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  s.SetBall({hl - r, 0.0}, {hl - r, 0.0});  // touching the line from the field
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
}

TEST_F(GoalRuleTest, OutsideThePostsIsNoGoal) {
  Scene s(0);
  GoalRule rule(config_);
  const double hl = s.config.field.HalfLength();
  const double hg = s.config.field.HalfGoalWidth();
  s.SetBall({hl + 0.05, hg + 1e-6}, {hl + 0.05, hg});
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  s.SetBall({hl + 0.05, -hg}, {hl + 0.05, -hg});  // on the post line: between them
  EXPECT_TRUE(rule.Observe(s.Facts()).has_value());
  // Beyond the back of the goal box (a tunnelled ball) is not a goal either.
  s.SetBall({hl + s.config.field.goal_depth + 1e-6, 0.0}, {hl, 0.0});
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
}

TEST_F(GoalRuleTest, BothGoalsInBothHalves) {
  for (int half : {0, 1}) {
    for (int goal : {-1, 1}) {
      Scene s(half);
      GoalRule rule(config_);
      const double hl = s.config.field.HalfLength();
      const double r = s.config.ball.radius;
      s.SetBall({goal * (hl + r + 0.01), 0.0}, {goal * hl, 0.0});
      const auto call = rule.Observe(s.Facts());
      ASSERT_TRUE(call.has_value());
      // Home defends -x in the first half and +x in the second.
      const int conceding = (goal == -1) == (half == 0) ? kHome : kAway;
      EXPECT_EQ(call->team, Opponent(conceding)) << "half " << half << " goal " << goal;
      EXPECT_EQ(call->restart_team, conceding);
    }
  }
}

TEST_F(GoalRuleTest, OwnGoalWhenTheConcedingTeamTouchedLast) {
  Scene s(1);  // second half: home defends +x
  GoalRule rule(config_);
  const double hl = s.config.field.HalfLength();
  s.SetBall({hl + 0.03, 0.0}, {hl, 0.0});
  rule.set_last_touch_team(kHome);
  auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kAway);
  EXPECT_TRUE(call->own_goal);
  EXPECT_EQ(call->restart_team, kHome);

  rule.set_last_touch_team(kAway);
  call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_FALSE(call->own_goal);

  rule.set_last_touch_team(-1);  // nobody touched since the restart
  call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_FALSE(call->own_goal);
}

}  // namespace
}  // namespace pitchlab
