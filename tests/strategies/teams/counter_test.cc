// counter: the low block presses with the blocker nearer to the ball and kicks it
// long to the open forward; the forwards wait high; past press_line the nearer
// forward attacks and the blockers stay deep; block/break switch with hysteresis.
#include "strategies/teams/counter.h"

#include <gtest/gtest.h>

#include "tests/strategies/teams/team_views.h"

namespace pitchlab {
namespace {

using test::DecideTicks;
using test::FarOpponents;
using test::ForwardSpeed;
using test::MakeTeam;
using test::ScriptedView;

using Shape = std::array<Vec2, kRobotsPerTeam>;
const Shape kShape{
    Vec2{-1.05, 0.0}, {-0.65, 0.3}, {-0.65, -0.3}, {0.4, 0.4}, {0.4, -0.4}};

TEST(CounterTest, NearerBlockerWinsTheBallInTheHomeHalfForwardsStayHigh) {
  auto s = MakeTeam<Counter>("counter");
  // Ball in the home half, on robot 2's side.
  const TeamView v = ScriptedView({-0.4, -0.35}, kShape, FarOpponents());
  DecideTicks(*s, v);
  EXPECT_EQ(s->mode(), Counter::kBlock);
  EXPECT_EQ(s->ball_goer(), 2);
  EXPECT_EQ(s->roles()[2], Counter::kWinner);
  EXPECT_EQ(s->roles()[1], Counter::kScreen);
  for (int r : {3, 4}) {
    EXPECT_EQ(s->roles()[r], Counter::kWaiting);
    EXPECT_FALSE(s->plan()[r].goes_for_ball);
    EXPECT_NEAR(s->plan()[r].target.x, s->counter_params().forward_x, 1e-12) << r;
  }
  // The screen stands between the ball and the own goal.
  const Vec2 screen = s->plan()[1].target;
  EXPECT_LT(screen.x, -0.4);
  EXPECT_LT(screen.y, 0.0);
  // The other side: robot 1 wins it.
  auto t = MakeTeam<Counter>("counter");
  DecideTicks(*t, ScriptedView({-0.4, 0.35}, kShape, FarOpponents()));
  EXPECT_EQ(t->ball_goer(), 1);
}

TEST(CounterTest, TheLongKickGoesToTheMoreOpenForward) {
  auto s = MakeTeam<Counter>("counter");
  Shape them = FarOpponents();
  them[1] = {0.45, 0.42};  // marks forward 3
  TeamView v = ScriptedView({-0.4, 0.0}, kShape, them);
  const Vec2 target = s->CounterTarget(v);
  EXPECT_NEAR(target.x, 0.4 + s->counter_params().lead, 1e-12);
  EXPECT_NEAR(target.y, -0.4, 1e-12);
  them[1] = {0.45, -0.42};  // now forward 4 is marked
  v = ScriptedView({-0.4, 0.0}, kShape, them);
  EXPECT_NEAR(s->CounterTarget(v).y, 0.4, 1e-12);
}

TEST(CounterTest, OnWinningTheBallTheBlockerKicksItForwardAtOnce) {
  auto s = MakeTeam<Counter>("counter");
  Shape us = kShape;
  us[1] = {-0.50, 0.0};  // facing +x, the ball just in front of it
  const TeamView v = ScriptedView({-0.44, 0.0}, us, FarOpponents());
  const TeamCommand cmd = DecideTicks(*s, v);
  EXPECT_EQ(s->ball_goer(), 1);
  // Lined up forward: it pushes through the ball at kick speed, no lining up.
  EXPECT_GT(ForwardSpeed(cmd.wheels[1]), 1.5);
  EXPECT_NEAR(cmd.wheels[1].left, cmd.wheels[1].right, 0.2);
}

TEST(CounterTest, PastThePressLineTheNearerForwardAttacksAndTheBlockStaysDeep) {
  auto s = MakeTeam<Counter>("counter");
  const TeamView v = ScriptedView({0.5, -0.3}, kShape, FarOpponents());
  DecideTicks(*s, v);
  EXPECT_EQ(s->mode(), Counter::kBreak);
  EXPECT_EQ(s->ball_goer(), 4);
  EXPECT_EQ(s->roles()[4], Counter::kStriker);
  EXPECT_EQ(s->roles()[3], Counter::kRunner);
  for (int r : {1, 2}) EXPECT_LT(s->plan()[r].target.x, -0.5) << r;
}

TEST(CounterTest, BlockAndBreakSwitchWithHysteresis) {
  auto s = MakeTeam<Counter>("counter");
  TeamView v = ScriptedView({-0.3, 0.0}, kShape, FarOpponents());
  DecideTicks(*s, v);
  ASSERT_EQ(s->mode(), Counter::kBlock);
  v.tick = 1;
  v.ball.pos = {0.03, 0.0};  // past the line, within the hysteresis
  DecideTicks(*s, v);
  EXPECT_EQ(s->mode(), Counter::kBlock);
  v.tick = 2;
  v.ball.pos = {0.08, 0.0};
  DecideTicks(*s, v);
  EXPECT_EQ(s->mode(), Counter::kBreak);
  v.tick = 3;
  v.ball.pos = {-0.03, 0.0};
  DecideTicks(*s, v);
  EXPECT_EQ(s->mode(), Counter::kBreak);
}

}  // namespace
}  // namespace pitchlab
