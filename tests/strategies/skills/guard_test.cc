// Positional skills (strategies/skills/guard.h) and the skill parameters, on scripted
// views played forward with a unicycle model (tests/strategies/test_views.h).
#include "strategies/skills/guard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "strategies/core/registry.h"
#include "strategies/skills/drive.h"
#include "strategies/skills/skill_params.h"
#include "tests/strategies/test_views.h"

namespace pitchlab {
namespace {

using test::ClearOthers;
using test::kEngineLike;
using test::kIdeal;
using test::MakeView;
using test::Place;
using test::Response;
using test::RunSkill;

constexpr int kRobot = 1;

TEST(HoldLineTest, GoesOntoTheLineAndTracksTheBallWithinLimits) {
  const SkillParams p;
  for (const Response& response : {kIdeal, kEngineLike}) {
    TeamView v = MakeView();
    ClearOthers(v, kRobot);
    Place(v, kRobot, {-0.8, 0.3}, 0.0);
    const double line = -1.05;
    v.ball = {{0.0, 0.1}, {}};
    auto hold = [&](const TeamView& view) {
      return HoldLine(view, kRobot, line, -0.17, 0.17, p);
    };
    auto path = RunSkill(v, kRobot, 240, hold, response);
    EXPECT_LT(std::abs(path.back().pos.x - line), p.line_tolerance);
    EXPECT_NEAR(path.back().pos.y, 0.1, 2.0 * p.position_tolerance);
    // The ball moves across: the robot follows along the line, staying on it.
    v.ball.pos.y = -0.12;
    path = RunSkill(v, kRobot, 180, hold, response);
    for (const BodyState& b : path) {
      EXPECT_LT(std::abs(b.pos.x - line), 2.0 * p.line_tolerance);
    }
    EXPECT_NEAR(path.back().pos.y, -0.12, 2.0 * p.position_tolerance);
    // Beyond the limit it stops at the limit.
    v.ball.pos.y = 0.6;
    path = RunSkill(v, kRobot, 180, hold, response);
    EXPECT_NEAR(path.back().pos.y, 0.17, 2.0 * p.position_tolerance);
  }
}

TEST(HoldLineTest, UsesWhereTheBallWillCrossAndAnOffset) {
  const SkillParams p;
  TeamView v = MakeView();
  v.ball = {{0.0, 0.0}, {-2.0, 0.4}};  // crosses x = -0.5 at y = 0.4 * 0.5 / 2 = 0.1
  const double line = -0.5;
  EXPECT_NEAR(HoldLineTarget(v, line, -1.0, 1.0, p).y, 0.1, 1e-12);
  EXPECT_NEAR(HoldLineTarget(v, line, -1.0, 1.0, p, 0.05).y, 0.15, 1e-12);
  EXPECT_NEAR(HoldLineTarget(v, line, -1.0, 0.12, p, 0.05).y, 0.12, 1e-12);
  EXPECT_EQ(HoldLineTarget(v, line, -1.0, 1.0, p).x, line);
}

TEST(AvoidTest, RepulsionPushesAwayWithinItsRadius) {
  const SkillParams p;
  EXPECT_EQ(Repulsion({0, 0}, {0.5, 0.0}, p), Vec2{});  // out of range
  const Vec2 near = Repulsion({0, 0}, {0.05, 0.0}, p);
  EXPECT_NEAR(near.x, -p.avoid_gain * (p.avoid_radius - 0.05) / p.avoid_radius, 1e-12);
  EXPECT_EQ(near.y, 0.0);
}

TEST(AvoidTest, PassesARobotInTheWayOnATangent) {
  const SkillParams p;
  TeamView v = MakeView();
  ClearOthers(v, kRobot);
  Place(v, kRobot, {-0.4, 0.0}, 0.0);
  // Nobody in the way: straight.
  EXPECT_EQ(AvoidingDirection(v, kRobot, {0.4, 0.0}, p), (Vec2{1.0, 0.0}));
  // A robot a little left of the path: pass it on the right, on the tangent.
  v.them[2].pos = {0.0, 0.02};
  const Vec2 d = AvoidingDirection(v, kRobot, {0.4, 0.0}, p);
  EXPECT_LT(d.y, 0.0);
  const Vec2 to_obstacle = v.them[2].pos - v.us[kRobot].pos;
  const double expected = std::atan2(to_obstacle.y, to_obstacle.x) -
                          std::asin(p.avoid_radius / to_obstacle.Norm());
  EXPECT_NEAR(std::atan2(d.y, d.x), expected, 1e-12);
  // Behind the target or behind the robot: ignored.
  v.them[2].pos = {0.6, 0.0};
  EXPECT_EQ(AvoidingDirection(v, kRobot, {0.4, 0.0}, p), (Vec2{1.0, 0.0}));
  v.them[2].pos = {-0.7, 0.0};
  EXPECT_EQ(AvoidingDirection(v, kRobot, {0.4, 0.0}, p), (Vec2{1.0, 0.0}));
}

TEST(AvoidTest, GoToPointAvoidingGetsRoundAndArrives) {
  const SkillParams p;
  for (const Response& response : {kIdeal, kEngineLike}) {
    TeamView v = MakeView();
    ClearOthers(v, kRobot);
    Place(v, kRobot, {-0.4, 0.0}, 0.0);
    v.them[2].pos = {0.0, 0.01};  // in the way
    const Vec2 target{0.4, 0.0};
    double closest = 1.0;
    auto path = RunSkill(
        v, kRobot, 600,
        [&](const TeamView& view) { return GoToPointAvoiding(view, kRobot, target, p); },
        response,
        [&](const TeamView& view) {
          closest = std::min(closest, Distance(view.us[kRobot].pos, view.them[2].pos));
        });
    // Clear of the other robot even corner to corner (half diagonals: 0.106 m).
    EXPECT_GT(closest, std::sqrt(2.0) * v.robot_size) << "robots would touch";
    EXPECT_LT(Distance(path.back().pos, target), 3.0 * p.position_tolerance);
  }
}

TEST(WallGuardTest, SlowsOnlyWhenDrivingIntoANearWall) {
  const SkillParams p;
  TeamView v = MakeView();
  const double half = 0.5 * v.robot_size;
  const double y = v.field->HalfWidth() - half - 0.02;  // 2 cm from the top wall
  Place(v, kRobot, {0.0, y}, 0.5 * kPi);
  const WheelCommand into = WallGuard(v, kRobot, {1.0, 1.0}, p);
  EXPECT_NEAR(into.left, p.wall_min_speed, 1e-12);  // 0.02 / 0.08 is below the floor
  EXPECT_NEAR(into.right, p.wall_min_speed, 1e-12);
  const WheelCommand away = WallGuard(v, kRobot, {-1.0, -1.0}, p);
  EXPECT_EQ(away.left, -1.0);
  // Further out, proportionally: 6 cm from the wall is 3/4 of the margin.
  Place(v, kRobot, {0.0, v.field->HalfWidth() - half - 0.06}, 0.5 * kPi);
  EXPECT_NEAR(WallGuard(v, kRobot, {1.0, 1.0}, p).left, 0.75, 1e-9);
  // Along the wall: untouched; turning is kept.
  Place(v, kRobot, {0.0, y}, 0.0);
  const WheelCommand along = WallGuard(v, kRobot, {0.8, 1.2}, p);
  EXPECT_EQ(along.left, 0.8);
  EXPECT_EQ(along.right, 1.2);
  Place(v, kRobot, {0.0, y}, 0.5 * kPi);
  const WheelCommand turning = WallGuard(v, kRobot, {0.8, 1.2}, p);
  EXPECT_NEAR(turning.right - turning.left, 0.4, 1e-12);
  // The goal mouth is open.
  Place(v, kRobot, {v.field->HalfLength() - half - 0.01, 0.0}, 0.0);
  EXPECT_EQ(WallGuard(v, kRobot, {1.0, 1.0}, p).left, 1.0);
  Place(v, kRobot, {v.field->HalfLength() - half - 0.01, 0.5}, 0.0);
  EXPECT_LT(WallGuard(v, kRobot, {1.0, 1.0}, p).left, 1.0);
}

TEST(SkillParamsTest, DeclaredWithOneCallAndReadBack) {
  SkillParams defaults;
  defaults.kick_speed = 2.0;
  defaults.allow_reverse = false;
  const ParamTable table = SkillParamTable(defaults, "keeper_");
  ASSERT_NE(table.Find("keeper_kick_speed"), nullptr);
  EXPECT_EQ(table.Find("keeper_kick_speed")->unit, "m/s");
  EXPECT_FALSE(table.Find("keeper_ball_deceleration")->tunable);
  EXPECT_TRUE(table.Find("keeper_heading_gain")->tunable);
  const SkillParams back = ReadSkillParams(table.Defaults("x"), "keeper_");
  EXPECT_EQ(back.kick_speed, 2.0);
  EXPECT_FALSE(back.allow_reverse);
  EXPECT_EQ(back.max_speed, SkillParams{}.max_speed);
  // Through a strategy: every field is a parameter of its spec.
  auto chaser = MakeStrategy("chaser(kick_speed=1.75,allow_reverse=false)");
  const SkillParams read = ReadSkillParams(chaser->params());
  EXPECT_EQ(read.kick_speed, 1.75);
  EXPECT_FALSE(read.allow_reverse);
  EXPECT_EQ(read.heading_gain, SkillParams{}.heading_gain);
}

}  // namespace
}  // namespace pitchlab
