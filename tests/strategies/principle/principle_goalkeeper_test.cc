// principle: the goalkeeper stays in its zone, tracks the ball's y on its line
// (clamped to the goal mouth), goes back into the zone, and clears a ball in its goal
// area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "strategies/principle/behaviours.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab {
namespace {

using test::FarOpponents;
using test::MakePrinciple;
using test::PlayForward;
using test::ScriptedView;

constexpr double kGoalLine = -1.1;  // the mirosot field's own goal line (team frame)

TeamView KeeperView(Vec2 ball, Vec2 keeper) {
  return ScriptedView(ball, {keeper, {-0.5, 0.6}, {-0.5, -0.6}, {0.2, 0.7}, {0.2, -0.7}},
                      FarOpponents());
}

TEST(PrincipleGoalkeeper, TracksTheBallOnItsLineInsideItsZone) {
  const PrincipleParams p = DefaultPrincipleParams();
  for (double ball_y : {-0.12, -0.05, 0.0, 0.08, 0.15}) {
    auto s = MakePrinciple();
    TeamView v = KeeperView({-0.4, ball_y}, {kGoalLine + 0.1, 0.0});
    const Rect zone = GoalkeeperZone(v, p);
    // Every tick of the way the keeper stays in its zone.
    for (int k = 0; k < 150; ++k) {
      v = PlayForward(*s, v, 1);
      ASSERT_TRUE(zone.Contains(v.us[0].pos)) << "ball y " << ball_y << " tick " << k;
    }
    EXPECT_NEAR(v.us[0].pos.y, ball_y, 0.02) << "ball y " << ball_y;
    EXPECT_NEAR(v.us[0].pos.x, kGoalLine + p.keeper_line, 0.025) << "ball y " << ball_y;
    EXPECT_FALSE(s->plan()[0].goes_for_ball);
  }
}

TEST(PrincipleGoalkeeper, ClampedToTheGoalMouth) {
  const PrincipleParams p = DefaultPrincipleParams();
  ASSERT_LE(p.keeper_reach, 0.2);  // within the 0.40 m goal mouth
  for (double ball_y : {-0.8, -0.5, 0.4, 0.85}) {
    auto s = MakePrinciple();
    TeamView v = KeeperView({-0.2, ball_y}, {kGoalLine + 0.05, 0.0});
    v = PlayForward(*s, v, 200);
    EXPECT_NEAR(s->plan()[0].target.y, std::copysign(p.keeper_reach, ball_y), 1e-12);
    EXPECT_NEAR(v.us[0].pos.y, std::copysign(p.keeper_reach, ball_y), 0.02);
    EXPECT_LE(std::abs(v.us[0].pos.y), 0.2);
  }
}

TEST(PrincipleGoalkeeper, FollowsWhereARollingBallWillCrossItsLine) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = KeeperView({-0.5, 0.3}, {kGoalLine + p.keeper_line, 0.0});
  // Rolling at 2 m/s towards the goal's centre: it crosses the keeper's line near y = 0
  // (ball.y - 0.3 * path fraction), although it is now at y = 0.3.
  const Vec2 to_goal = (Vec2{kGoalLine + p.keeper_line, 0.05} - v.ball.pos).Normalized();
  v.ball.vel = to_goal * 2.0;
  s->Decide(v);
  EXPECT_NEAR(s->plan()[0].target.y, 0.05, 1e-6);
}

TEST(PrincipleGoalkeeper, OutsideItsZoneGoesBackIntoIt) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = KeeperView({0.3, -0.1}, {-0.6, 0.4});
  const Rect zone = GoalkeeperZone(v, p);
  ASSERT_FALSE(zone.Contains(v.us[0].pos));
  bool inside = false;
  for (int k = 0; k < 240 && !inside; ++k) {
    v = PlayForward(*s, v, 1);
    inside = zone.Contains(v.us[0].pos);
  }
  EXPECT_TRUE(inside);
  v = PlayForward(*s, v, 120);
  EXPECT_TRUE(zone.Contains(v.us[0].pos));
  EXPECT_NEAR(v.us[0].pos.y, -0.1, 0.02);
}

TEST(PrincipleGoalkeeper, ClearsABallInTheGoalArea) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  // Ball in the goal area, in front of the keeper; a defender right outside it.
  TeamView v = ScriptedView(
      {kGoalLine + 0.1, 0.12},
      {Vec2{kGoalLine + 0.04, 0.05}, {-0.8, 0.15}, {-0.5, -0.6}, {0.2, 0.7}, {0.2, -0.7}},
      FarOpponents());
  ASSERT_TRUE(GoalkeeperClears(v, p));
  s->Decide(v);
  EXPECT_TRUE(s->plan()[0].goes_for_ball);
  EXPECT_EQ(s->ball_goer(), 0);
  for (int r = 1; r < kRobotsPerTeam; ++r) EXPECT_FALSE(s->plan()[r].goes_for_ball) << r;
  // The clearing kick goes up the field towards the ball's side (+y here).
  const Vec2 dir = (ClearingTarget(v, p) - v.ball.pos).Normalized();
  EXPECT_NEAR(dir.x, std::cos(p.keeper_clear_angle), 1e-12);
  EXPECT_NEAR(dir.y, std::sin(p.keeper_clear_angle), 1e-12);
  // Played forward, the keeper reaches the ball.
  double nearest = Distance(v.us[0].pos, v.ball.pos);
  for (int k = 0; k < 90; ++k) {
    v = PlayForward(*s, v, 1);
    nearest = std::min(nearest, Distance(v.us[0].pos, v.ball.pos));
  }
  EXPECT_LT(nearest, p.possession_distance);
}

TEST(PrincipleGoalkeeper, DoesNotClearABallOutsideTheGoalArea) {
  const PrincipleParams p = DefaultPrincipleParams();
  const double margin = std::max(p.keeper_clear_margin, p.area_margin);
  const TeamView v =
      KeeperView({kGoalLine + 0.15 + margin + 0.02, 0.0}, {kGoalLine + 0.05, 0.0});
  EXPECT_FALSE(GoalkeeperClears(v, p));
  auto s = MakePrinciple();
  s->Decide(v);
  EXPECT_FALSE(s->plan()[0].goes_for_ball);
  EXPECT_NE(s->ball_goer(), 0);
}

}  // namespace
}  // namespace pitchlab
