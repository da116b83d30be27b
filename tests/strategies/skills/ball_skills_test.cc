// Ball skills (strategies/skills/ball.h): prediction, interception and the kick, on
// scripted views played forward with a unicycle model (tests/strategies/test_views.h).
#include <gtest/gtest.h>

#include <cmath>

#include "base/rng.h"
#include "strategies/core/registry.h"
#include "strategies/skills/ball.h"
#include "strategies/skills/drive.h"
#include "strategies/skills/field.h"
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

TEST(KickTest, ApproachFromTheWrongSideGoesRoundAndBehindTheBall) {
  SkillParams p;
  TeamView v = MakeView();
  ClearOthers(v, kRobot);
  const Vec2 ball{0.0, 0.1};
  const Vec2 goal = test::TestField().HalfLength() * Vec2{1.0, 0.0};
  v.ball.pos = ball;
  // Between the ball and the goal, facing the ball.
  Place(v, kRobot, {0.3, 0.1}, kPi);
  const Vec2 u = KickDirection(v, ball, goal, p);
  EXPECT_NEAR(u.x, (goal - ball).Normalized().x, 1e-12);  // open field: straight
  EXPECT_EQ(KickPhaseFor(v.us[kRobot].pos, kPi, ball, u, p), KickPhase::kGoRound);
  const double contact = 0.5 * std::sqrt(2.0) * v.robot_size + v.ball_radius;
  bool pushed = false;
  for (int k = 0; k < 600 && !pushed; ++k) {
    const BodyState& b = v.us[kRobot];
    pushed = KickPhaseFor(b.pos, b.heading, ball, u, p) == KickPhase::kPush;
    if (pushed) break;
    // The ball is held still: the robot must not touch it before lining up.
    ASSERT_GT(Distance(b.pos, ball), contact) << "step " << k;
    test::StepUnicycle(v.us[kRobot], KickBall(v, kRobot, ball, goal, p), v, kEngineLike);
  }
  ASSERT_TRUE(pushed);
  const BodyState& b = v.us[kRobot];
  EXPECT_LT((b.pos - ball).Dot(u), -0.5 * p.kick_behind_distance);    // behind the ball
  EXPECT_LT(std::abs(u.Cross(b.pos - ball)), p.kick_align_distance);  // on the line
  // Then it pushes through towards the goal at kick speed.
  WheelCommand push = KickBall(v, kRobot, ball, goal, p);
  const double forward = 0.5 * (push.left + push.right);
  const double along = forward * UnitFromAngle(b.heading).Dot(u);
  EXPECT_GT(along, 0.5 * p.kick_speed);
}

TEST(KickTest, BallInACornerIsKickedOffTheWalls) {
  const SkillParams p;
  TeamView v = MakeView();
  const FieldGeometry& f = *v.field;
  // In the top right corner, aiming at the goal below it: the point behind the ball
  // on the ball-goal line lies beyond the top wall.
  const Vec2 ball{f.HalfLength() - 0.025, f.HalfWidth() - 0.08};
  const Vec2 goal{f.HalfLength(), 0.0};
  const Vec2 u = KickDirection(v, ball, goal, p);
  EXPECT_NEAR(u.Norm(), 1.0, 1e-12);
  EXPECT_LT(u.y, 0.0);  // still down, towards the goal side...
  EXPECT_GT(u.x, 0.1);  // ...but from a reachable point behind and to the left
  const Vec2 lining_up = ball - u * p.kick_behind_distance;
  EXPECT_LE(lining_up.y, f.HalfWidth() - 0.5 * v.robot_size - 0.005);
  EXPECT_LE(lining_up.x, f.HalfLength() - 0.5 * v.robot_size - 0.005);
  // Every waypoint of the approach is inside the walls: play it out from midfield.
  ClearOthers(v, kRobot);
  Place(v, kRobot, {0.5, 0.3}, 0.0);
  v.ball.pos = ball;
  bool pushed = false;
  for (int k = 0; k < 600 && !pushed; ++k) {
    const BodyState& b = v.us[kRobot];
    pushed = KickPhaseFor(b.pos, b.heading, ball, u, p) == KickPhase::kPush;
    if (pushed) break;  // the push itself drives into the ball, towards the walls
    test::StepUnicycle(v.us[kRobot], KickBall(v, kRobot, ball, goal, p), v, kEngineLike);
    ASSERT_LT(std::abs(v.us[kRobot].pos.y), f.HalfWidth() - 0.5 * v.robot_size);
    ASSERT_LT(std::abs(v.us[kRobot].pos.x), f.HalfLength() - 0.5 * v.robot_size);
  }
  EXPECT_TRUE(pushed);
}

TEST(KickTest, LinedUpRobotPushesStraightThrough) {
  const SkillParams p;
  TeamView v = MakeView();
  ClearOthers(v, kRobot);
  v.ball.pos = {0.2, 0.0};
  Place(v, kRobot, {0.05, 0.0}, 0.0);
  const Vec2 goal{1.1, 0.0};
  const WheelCommand c = KickTowards(v, kRobot, goal, p);
  EXPECT_DOUBLE_EQ(c.left, c.right);
  EXPECT_NEAR(c.left, p.kick_speed, 1e-12);
  // Facing the other way it pushes backwards (robots are symmetric).
  Place(v, kRobot, {0.05, 0.0}, kPi);
  const WheelCommand back = KickTowards(v, kRobot, goal, p);
  EXPECT_NEAR(back.left, -p.kick_speed, 1e-12);
  // Lined up but turned sideways: it turns first.
  Place(v, kRobot, {0.05, 0.0}, 0.5 * kPi);
  const WheelCommand turn = KickTowards(v, kRobot, goal, p);
  EXPECT_DOUBLE_EQ(turn.left, -turn.right);
}

TEST(BallPredictionTest, RollsWithConstantDecelerationAndStops) {
  BallState ball{{0.0, 0.0}, {1.0, 0.0}};
  // s(t) = v t - a t^2 / 2 while rolling, v^2 / 2a after it stops.
  EXPECT_NEAR(PredictBall(ball, 0.5, 0.9).x, 0.5 - 0.5 * 0.9 * 0.25, 1e-12);
  EXPECT_NEAR(PredictBall(ball, 5.0, 0.9).x, 1.0 / 1.8, 1e-12);
  EXPECT_NEAR(BallStopTime(ball, 0.9), 1.0 / 0.9, 1e-12);
  ball.vel = {0.0, -2.0};
  EXPECT_NEAR(PredictBall(ball, 1.0, 0.9).y, -(2.0 - 0.45), 1e-12);
  EXPECT_EQ(PredictBall(BallState{{0.3, 0.4}, {}}, 2.0, 0.9), (Vec2{0.3, 0.4}));
}

TEST(BallPredictionTest, CrossingYOfALine) {
  const SkillParams p;
  TeamView v = MakeView();
  v.ball = {{0.0, 0.0}, {-1.0, 0.5}};
  // Reaches x = -0.5 after a path of 0.5 * sqrt(1.25) m < its rolling range 1.25 / 1.8 m.
  EXPECT_NEAR(BallYAtLine(v, -0.5, p), 0.25, 1e-12);
  v.ball.vel = {-0.5, 0.25};  // stops after 0.3125 / 1.8 m: never gets there
  EXPECT_EQ(BallYAtLine(v, -0.5, p), 0.0);
  v.ball.vel = {1.0, 0.5};  // rolling away
  EXPECT_EQ(BallYAtLine(v, -0.5, p), 0.0);
}

TEST(InterceptTest, AimsAheadOfAMovingBall) {
  const SkillParams p;
  TeamView v = MakeView();
  ClearOthers(v, kRobot);
  v.ball = {{0.0, 0.0}, {1.0, 0.0}};
  Place(v, kRobot, {0.5, 0.4}, 0.0);
  const Interception at = PredictInterception(v, kRobot, p);
  ASSERT_TRUE(at.reachable);
  EXPECT_GT(at.point.x, 0.05);              // ahead of the ball
  EXPECT_LT(at.point.x, 1.0 / 1.8 + 1e-9);  // not beyond where it stops
  EXPECT_NEAR(at.point.y, 0.0, 1e-12);
  EXPECT_GT(at.time, 0.0);
  // The earliest such point: one step earlier the robot could not be there in time.
  const double contact = 0.5 * v.robot_size + v.ball_radius;
  const Vec2 self = v.us[kRobot].pos;
  EXPECT_LE(Distance(self, at.point) - contact, p.intercept_speed * at.time + 1e-12);
  const double earlier = at.time - v.dt;
  EXPECT_GT(Distance(self, PredictBall(v.ball, earlier, p.ball_deceleration)) - contact,
            p.intercept_speed * earlier);
  // A ball at rest is met where it lies.
  v.ball.vel = {};
  EXPECT_EQ(PredictInterception(v, kRobot, p).point, v.ball.pos);
  // The intercept skill heads for the point, which lies off the robot's axis: it
  // turns (unequal wheels) rather than driving straight on.
  v.ball.vel = {1.0, 0.0};
  const WheelCommand c = InterceptBall(v, kRobot, p);
  EXPECT_NE(c.left, c.right);
}

// The interception search as first written: every sample up to the horizon, the ball's
// position from PredictBall. PredictInterception skips the samples after the ball has
// stopped; it must give exactly this, bit for bit.
Interception InterceptionBySampling(const TeamView& view, int robot,
                                    const SkillParams& p) {
  const Vec2 self = view.us[robot].pos;
  const double contact = 0.5 * view.robot_size + view.ball_radius;
  const double step = view.dt > 0.0 ? view.dt : 1.0 / 60.0;
  const int steps = static_cast<int>(std::ceil(p.intercept_horizon / step));
  Vec2 point = view.ball.pos;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    point = ClampToField(*view.field, PredictBall(view.ball, t, p.ball_deceleration),
                         view.ball_radius);
    if (Distance(self, point) - contact <= p.intercept_speed * t) return {point, t, true};
  }
  return {point, steps * step, false};
}

TEST(InterceptTest, SameAsSamplingEveryStepOverManyPositions) {
  Rng rng(99);
  int reachable = 0, unreachable = 0, still = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    SkillParams p;
    p.intercept_speed = rng.Uniform(0.1, 3.0);
    p.intercept_horizon = rng.Uniform(0.1, 5.0);
    p.ball_deceleration = trial % 7 == 0 ? 0.0 : rng.Uniform(0.0, 3.0);
    TeamView v = MakeView();
    ClearOthers(v, kRobot);
    v.ball.pos = {rng.Uniform(-1.1, 1.1), rng.Uniform(-0.9, 0.9)};
    const double speed = trial % 5 == 0 ? 0.0 : rng.Uniform(0.0, 3.0);
    const double angle = rng.Uniform(-kPi, kPi);
    v.ball.vel = {speed * std::cos(angle), speed * std::sin(angle)};
    Place(v, kRobot, {rng.Uniform(-1.1, 1.1), rng.Uniform(-0.9, 0.9)}, 0.0);
    const Interception want = InterceptionBySampling(v, kRobot, p);
    const Interception got = PredictInterception(v, kRobot, p);
    ASSERT_EQ(got.reachable, want.reachable) << "trial " << trial;
    ASSERT_EQ(got.time, want.time) << "trial " << trial;
    ASSERT_EQ(got.point, want.point) << "trial " << trial;
    (want.reachable ? reachable : unreachable) += 1;
    if (speed == 0.0 || p.ball_deceleration > 0.0) ++still;
  }
  // The positions cover both outcomes and balls that stop within the horizon.
  EXPECT_GT(reachable, 1000);
  EXPECT_GT(unreachable, 1000);
  EXPECT_GT(still, 1000);
}

}  // namespace
}  // namespace pitchlab
