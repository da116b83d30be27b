// principle: the league-rule guards. One ball-goer; no field robot into its own goal
// area; at most three (goalkeeper included) into its own penalty area; at most one into
// the opponents' goal area; checked over sweeps of ball positions and team shapes, and
// over played-forward sequences.
#include <gtest/gtest.h>

#include <vector>

#include "engine/tick_facts.h"
#include "strategies/principle/rule_guards.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab {
namespace {

using test::FarOpponents;
using test::MakePrinciple;
using test::PlayForward;
using test::ScriptedView;
using test::TestField;

using Shape = std::array<Vec2, kRobotsPerTeam>;

// Team shapes: spread out, crowding our goal, crowding theirs.
std::vector<Shape> Shapes() {
  return {
      {Vec2{-1.0, 0.0}, {-0.6, 0.4}, {-0.6, -0.4}, {-0.3, 0.6}, {-0.3, -0.6}},
      {Vec2{-1.0, 0.0}, {-0.85, 0.1}, {-0.85, -0.1}, {-0.9, 0.3}, {-0.7, -0.3}},
      {Vec2{-1.05, 0.1}, {0.9, 0.1}, {0.95, -0.1}, {0.85, 0.3}, {1.0, 0.3}},
      {Vec2{-1.0, 0.0}, {-0.2, 0.05}, {0.1, -0.05}, {-0.95, 0.35}, {0.95, -0.3}},
  };
}

struct Counts {
  int own_goal_area = 0, own_penalty_area = 0, their_goal_area = 0;
};

// Robots that would be in each area standing at `points` (the league's "over half").
Counts CountAt(const std::array<Vec2, kRobotsPerTeam>& points, double robot_size) {
  const FieldGeometry& f = TestField();
  Counts c;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    c.own_goal_area += RobotInArea(GoalArea(f, -1), points[r], robot_size);
    c.own_penalty_area += RobotInArea(PenaltyArea(f, -1), points[r], robot_size);
    c.their_goal_area += RobotInArea(GoalArea(f, +1), points[r], robot_size);
  }
  return c;
}

std::array<Vec2, kRobotsPerTeam> Targets(const Principle& s, const TeamView& v) {
  std::array<Vec2, kRobotsPerTeam> t;
  for (int r = 0; r < kRobotsPerTeam; ++r) t[r] = s.plan()[r].target;
  // The goalkeeper is in its goal area whatever its target: count it there.
  t[0] = v.us[0].pos;
  return t;
}

TEST(PrincipleGuards, OneBallGoerAndAreaLimitsOverASweep) {
  int views = 0;
  for (const Shape& shape : Shapes()) {
    for (double x = -1.07; x <= 1.07; x += 0.06) {
      for (double y = -0.85; y <= 0.86; y += 0.1) {
        auto s = MakePrinciple();
        TeamView v = ScriptedView({x, y}, shape, FarOpponents());
        for (int tick = 0; tick < 2; ++tick) {  // the first tick and a settled one
          v.tick = tick;
          s->Decide(v);
          int goers = 0;
          for (int r = 0; r < kRobotsPerTeam; ++r) goers += s->plan()[r].goes_for_ball;
          ASSERT_EQ(goers, 1) << "ball (" << x << ", " << y << ")";
          ASSERT_TRUE(s->plan()[s->ball_goer()].goes_for_ball);
          const Counts c = CountAt(Targets(*s, v), v.robot_size);
          ASSERT_LE(c.own_goal_area, 1) << "ball (" << x << ", " << y << ")";
          ASSERT_LE(c.own_penalty_area, 3) << "ball (" << x << ", " << y << ")";
          ASSERT_LE(c.their_goal_area, 1) << "ball (" << x << ", " << y << ")";
          // No field robot's target inside its own goal area at all.
          for (int r = 1; r < kRobotsPerTeam; ++r) {
            ASSERT_FALSE(GoalArea(TestField(), -1).Contains(s->plan()[r].target))
                << "robot " << r << " ball (" << x << ", " << y << ")";
          }
          ++views;
        }
      }
    }
  }
  EXPECT_GT(views, 1000);
}

// Played forward (kinematic model, no collisions) from a shape crowding its own
// penalty area with the ball inside it: after the referee's persistence window the
// penalty area never holds more than three, and the goal area never more than the
// goalkeeper.
TEST(PrincipleGuards, CrowdedPenaltyAreaIsClearedAndStaysLegal) {
  const int persistence = 20;  // RefereeConfig::area_persistence_ticks
  for (Vec2 ball :
       {Vec2{-0.85, 0.0}, Vec2{-0.9, 0.3}, Vec2{-0.8, -0.35}, Vec2{-1.0, 0.1}}) {
    auto s = MakePrinciple();
    TeamView v = ScriptedView(
        ball, {Vec2{-1.0, 0.0}, {-0.85, 0.15}, {-0.85, -0.15}, {-0.9, 0.3}, {-0.8, -0.3}},
        FarOpponents());
    ASSERT_EQ(CountAt({v.us[0].pos, v.us[1].pos, v.us[2].pos, v.us[3].pos, v.us[4].pos},
                      v.robot_size)
                  .own_penalty_area,
              5);
    for (int k = 0; k < 300; ++k) {
      v = PlayForward(*s, v, 1);
      const Counts c =
          CountAt({v.us[0].pos, v.us[1].pos, v.us[2].pos, v.us[3].pos, v.us[4].pos},
                  v.robot_size);
      if (c.own_goal_area > 1) {
        for (int r = 0; r < 5; ++r) {
          std::printf("r%d pos %.3f %.3f target %.3f %.3f g%d role %d guarded %d\n", r,
                      v.us[r].pos.x, v.us[r].pos.y, s->plan()[r].target.x,
                      s->plan()[r].target.y, s->plan()[r].goes_for_ball,
                      (int)s->roles()[r], s->plan()[r].guarded);
        }
      }
      ASSERT_LE(c.own_goal_area, 1)
          << "ball (" << ball.x << ", " << ball.y << ") tick " << k;
      if (k >= persistence) {
        ASSERT_LE(c.own_penalty_area, 3)
            << "ball (" << ball.x << ", " << ball.y << ") tick " << k;
      }
    }
  }
}

// Robots crossing in front of their own goal go round the goal area, never through.
TEST(PrincipleGuards, PathsGoRoundTheOwnGoalArea) {
  const PrincipleParams p = DefaultPrincipleParams();
  const Rect area = GoalArea(TestField(), -1);
  TeamView v = ScriptedView(
      {-1.0, -0.6}, {Vec2{-1.05, 0.0}, {-1.0, 0.5}, {-0.4, 0.6}, {0.3, 0.6}, {0.3, -0.6}},
      FarOpponents());
  // Robot 1 beside the goal area, the ball beyond it on the other side.
  ASSERT_TRUE(SegmentCrosses(area, v.us[1].pos, v.ball.pos));
  auto s = MakePrinciple();
  for (int k = 0; k < 240; ++k) {
    v = PlayForward(*s, v, 1);
    for (int r = 1; r < kRobotsPerTeam; ++r) {
      ASSERT_FALSE(RobotInArea(area, v.us[r].pos, v.robot_size))
          << "robot " << r << " tick " << k;
    }
  }
  (void)p;
}

TEST(PrincipleGuards, OnlyOneAttackerIntoTheOpponentsGoalArea) {
  auto s = MakePrinciple();
  // Ball in their goal area; the attacker and the supporter both near it.
  TeamView v = ScriptedView(
      {1.0, 0.05}, {Vec2{-1.0, 0.0}, {0.85, 0.0}, {0.9, 0.2}, {-0.3, 0.0}, {-0.6, 0.0}},
      FarOpponents());
  for (int k = 0; k < 200; ++k) {
    v = PlayForward(*s, v, 1);
    int in = 0;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      in += RobotInArea(GoalArea(TestField(), +1), v.us[r].pos, v.robot_size);
    }
    ASSERT_LE(in, 1) << "tick " << k;
  }
}

TEST(PrincipleGuards, GeometryHelpers) {
  const Rect area = GoalArea(TestField(), -1);  // x [-1.1, -0.95], y [-0.25, 0.25]
  TeamView v = test::MakeView();
  // A point inside goes to the nearest reachable side (never over the goal line).
  const Vec2 out = PushOut(v, area, {-1.05, 0.2}, 0.03);
  EXPECT_NEAR(out.x, -1.05, 1e-12);
  EXPECT_NEAR(out.y, 0.28, 1e-12);
  const Vec2 ahead = PushOut(v, area, {-0.97, 0.0}, 0.03);
  EXPECT_NEAR(ahead.x, -0.92, 1e-12);
  EXPECT_NEAR(ahead.y, 0.0, 1e-12);
  EXPECT_EQ(PushOut(v, area, {-0.5, 0.0}, 0.03), (Vec2{-0.5, 0.0}));
  EXPECT_TRUE(SegmentCrosses(area, {-1.0, 0.5}, {-1.0, -0.5}));
  EXPECT_FALSE(SegmentCrosses(area, {-0.9, 0.5}, {-0.9, -0.5}));
  EXPECT_FALSE(SegmentCrosses(area, {-1.0, 0.5}, {-0.5, 0.6}));
  // Beside the area: its own corner; in front: the target's.
  const Vec2 beside = DetourCorner(v, area, {-1.0, 0.5}, {-1.0, -0.5});
  EXPECT_NEAR(beside.x, -0.95, 1e-12);
  EXPECT_NEAR(beside.y, 0.25, 1e-12);
  const Vec2 front = DetourCorner(v, area, {-0.9, 0.0}, {-1.05, -0.4});
  EXPECT_NEAR(front.x, -0.95, 1e-12);
  EXPECT_NEAR(front.y, -0.25, 1e-12);
  // Cover point: ball_standoff from the ball towards the own goal.
  const PrincipleParams p = DefaultPrincipleParams();
  v.ball.pos = {0.0, 0.0};
  const Vec2 cover = CoverPoint(v, p);
  EXPECT_NEAR(cover.x, -p.ball_standoff, 1e-12);
  EXPECT_NEAR(cover.y, 0.0, 1e-12);
}

TEST(PrincipleGuards, ExtraBallGoersAreSentToCover) {
  const PrincipleParams p = DefaultPrincipleParams();
  TeamView v = test::MakeView();
  v.ball.pos = {0.2, 0.1};
  Plan plan{};
  for (int r = 0; r < kRobotsPerTeam; ++r) plan[r].target = v.us[r].pos;
  plan[2].goes_for_ball = plan[3].goes_for_ball = plan[4].goes_for_ball = true;
  EXPECT_EQ(GuardBallGoers(v, 3, plan, p), 3);
  EXPECT_TRUE(plan[3].goes_for_ball);
  EXPECT_FALSE(plan[2].goes_for_ball);
  EXPECT_FALSE(plan[4].goes_for_ball);
  EXPECT_TRUE(plan[2].guarded);
  EXPECT_EQ(plan[2].target, CoverPoint(v, p));
  // The preferred robot is not going: the lowest index that is keeps the ball.
  plan[2].goes_for_ball = plan[4].goes_for_ball = true;
  plan[3].goes_for_ball = false;
  EXPECT_EQ(GuardBallGoers(v, 1, plan, p), 2);
}

}  // namespace
}  // namespace pitchlab

namespace pitchlab {
namespace {

// Next to the opponents' goalkeeper in its goal area, a robot driving at it backs off
// (straight away, out of the area); one moving away is left alone.
TEST(PrincipleGuards, DoesNotPushTheirGoalkeeper) {
  const PrincipleParams p = DefaultPrincipleParams();
  TeamView v = test::ScriptedView(
      {0.6, 0.7}, {Vec2{-1.0, 0.0}, {1.0, 0.02}, {0.2, 0.4}, {-0.3, 0.0}, {-0.6, 0.0}},
      {Vec2{1.06, 0.0}, {0.5, 0.5}, {0.5, -0.5}, {0.3, 0.0}, {0.0, 0.6}});
  ASSERT_EQ(TheirGoalkeeper(v), 0);
  Plan plan{};
  for (int r = 0; r < kRobotsPerTeam; ++r) plan[r].target = v.us[r].pos;
  plan[1].wheels = {1.0, 1.0};  // robot 1 faces +x: straight at the keeper
  GuardTheirGoalkeeper(v, plan, p);
  EXPECT_TRUE(plan[1].guarded);
  EXPECT_LT(plan[1].target.x, v.us[1].pos.x);  // away from it...
  EXPECT_FALSE(RobotInArea(GoalArea(TestField(), +1), plan[1].target, v.robot_size));
  EXPECT_LT(test::ForwardSpeed(plan[1].wheels), -1.0);  // ...at once, backing up
  // Driving away: no correction.
  Plan away{};
  for (int r = 0; r < kRobotsPerTeam; ++r) away[r].target = v.us[r].pos;
  away[1].wheels = {-1.0, -1.0};
  GuardTheirGoalkeeper(v, away, p);
  EXPECT_FALSE(away[1].guarded);
  // No goalkeeper in its goal area: nothing to guard.
  v.them[0].pos = {0.8, 0.0};
  EXPECT_EQ(TheirGoalkeeper(v), -1);
}

}  // namespace
}  // namespace pitchlab
