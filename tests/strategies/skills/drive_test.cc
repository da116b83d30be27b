// Motion skills (strategies/skills/drive.h) on scripted views, played forward with a
// unicycle model (tests/strategies/test_views.h), ideal and with the engine's motor
// response.
#include "strategies/skills/drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "strategies/core/registry.h"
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

TEST(WheelsTest, TwistBecomesWheelSpeedsWithTurnPriority) {
  const TeamView v = MakeView();
  const WheelCommand straight = WheelsFromTwist(1.0, 0.0, v);
  EXPECT_DOUBLE_EQ(straight.left, 1.0);
  EXPECT_DOUBLE_EQ(straight.right, 1.0);
  const WheelCommand turn = WheelsFromTwist(0.0, 10.0, v);  // counter-clockwise
  EXPECT_DOUBLE_EQ(turn.right, 10.0 * 0.5 * v.wheel_track);
  EXPECT_DOUBLE_EQ(turn.left, -turn.right);
  // Too fast: the turn is kept, the forward speed gives way.
  const WheelCommand both = WheelsFromTwist(10.0, 10.0, v);
  EXPECT_DOUBLE_EQ(both.right, v.max_wheel_speed);
  EXPECT_DOUBLE_EQ(both.right - both.left, 10.0 * v.wheel_track);
  const WheelCommand spin = WheelsFromTwist(0.0, 1000.0, v);
  EXPECT_DOUBLE_EQ(spin.right, v.max_wheel_speed);
  EXPECT_DOUBLE_EQ(spin.left, -v.max_wheel_speed);
  const WheelCommand bad = ClampWheels({NAN, INFINITY}, 2.0);
  EXPECT_EQ(bad.left, 0.0);
  EXPECT_EQ(bad.right, 0.0);
}

TEST(GoToPointTest, TurnsTowardsAndReachesPointsAllAround) {
  const SkillParams p;
  for (const Response& response : {kIdeal, kEngineLike}) {
    for (int k = 0; k < 12; ++k) {
      const double angle = k * kPi / 6.0;
      TeamView v = MakeView();
      ClearOthers(v, kRobot);
      Place(v, kRobot, {0.0, 0.0}, 0.3);
      const Vec2 target = UnitFromAngle(angle) * 0.6;
      auto path = RunSkill(
          v, kRobot, 360,
          [&](const TeamView& view) { return GoToPoint(view, kRobot, target, p); },
          response);
      EXPECT_LT(Distance(path.back().pos, target), 2.0 * p.position_tolerance)
          << "angle " << angle << " response tau " << response.linear_tau;
      EXPECT_LT(path.back().vel.Norm(), 0.05);
      // Never wildly off course: the path stays within the circle through both ends.
      for (const BodyState& b : path) EXPECT_LT(Distance(b.pos, target), 0.75);
    }
  }
}

TEST(GoToPointTest, FirstTurnsTheNearWay) {
  const SkillParams p;
  TeamView v = MakeView();
  Place(v, kRobot, {0.0, 0.0}, 0.0);
  // Target to the left and ahead: a counter-clockwise turn (right wheel faster).
  const WheelCommand left = GoToPoint(v, kRobot, {0.3, 0.3}, p);
  EXPECT_GT(left.right, left.left);
  // To the right: clockwise.
  const WheelCommand right = GoToPoint(v, kRobot, {0.3, -0.3}, p);
  EXPECT_LT(right.right, right.left);
  // Straight ahead: both wheels forward, equal.
  const WheelCommand ahead = GoToPoint(v, kRobot, {0.5, 0.0}, p);
  EXPECT_GT(ahead.left, 0.0);
  EXPECT_DOUBLE_EQ(ahead.left, ahead.right);
  // Arrived: nothing.
  const WheelCommand here = GoToPoint(v, kRobot, {0.005, 0.0}, p);
  EXPECT_EQ(here.left, 0.0);
  EXPECT_EQ(here.right, 0.0);
  // Commands stay within the view's limit, whatever the gains.
  SkillParams wild = p;
  wild.max_speed = 3.0;
  wild.heading_gain = 60.0;
  wild.max_turn_rate = 70.0;
  v.max_wheel_speed = 1.0;
  const WheelCommand capped = GoToPoint(v, kRobot, {0.3, 0.6}, wild);
  EXPECT_LE(std::abs(capped.left), 1.0);
  EXPECT_LE(std::abs(capped.right), 1.0);
}

TEST(GoToPointTest, DrivesBackwardsToATargetBehind) {
  const SkillParams p;
  TeamView v = MakeView();
  ClearOthers(v, kRobot);
  Place(v, kRobot, {0.0, 0.0}, 0.0);
  const Vec2 target{-0.5, 0.0};
  const WheelCommand first = GoToPoint(v, kRobot, target, p);
  EXPECT_LT(first.left, 0.0);
  EXPECT_DOUBLE_EQ(first.left, first.right);
  auto path = RunSkill(
      v, kRobot, 240,
      [&](const TeamView& view) { return GoToPoint(view, kRobot, target, p); },
      kEngineLike);
  EXPECT_LT(Distance(path.back().pos, target), 2.0 * p.position_tolerance);
  for (const BodyState& b : path) EXPECT_LT(std::abs(b.heading), 0.05);  // never turned

  // Without reverse it turns round first: wheels in opposite directions.
  SkillParams forward_only = p;
  forward_only.allow_reverse = false;
  Place(v, kRobot, {0.0, 0.0}, 0.0);
  const WheelCommand turn = GoToPoint(v, kRobot, target, forward_only);
  EXPECT_LT(turn.left * turn.right, 0.0);
}

TEST(GoToPointTest, ReverseHysteresisKeepsAMovingRobotsDirection) {
  const SkillParams p;
  TeamView v = MakeView();
  Place(v, kRobot, {0.0, 0.0}, 0.0);
  const Vec2 target = UnitFromAngle(0.5 * kPi + 0.1) * 0.5;  // just behind the side
  // Standing: it takes the nearer end (backwards).
  EXPECT_TRUE(SteerTowards(v.us[kRobot], target, p).reverse);
  // Moving forward: it keeps driving forwards.
  v.us[kRobot].vel = {1.0, 0.0};
  EXPECT_FALSE(SteerTowards(v.us[kRobot], target, p).reverse);
}

TEST(TurnToHeadingTest, TurnsInPlaceTheShortWay) {
  const SkillParams p;
  TeamView v = MakeView();
  Place(v, kRobot, {0.0, 0.0}, 0.0);
  const WheelCommand ccw = TurnToHeading(v, kRobot, 1.0, p, /*either_end=*/false);
  EXPECT_GT(ccw.right, 0.0);
  EXPECT_DOUBLE_EQ(ccw.left, -ccw.right);
  // Either end: heading pi - 0.2 is the back end turned 0.2 clockwise, a small
  // clockwise turn rather than a large counter-clockwise one.
  const WheelCommand either = TurnToHeading(v, kRobot, kPi - 0.2, p, /*either_end=*/true);
  EXPECT_LT(either.right, 0.0);
  for (const Response& response : {kIdeal, kEngineLike}) {
    Place(v, kRobot, {0.0, 0.0}, 0.0);
    auto path = RunSkill(
        v, kRobot, 120,
        [&](const TeamView& view) { return TurnToHeading(view, kRobot, 2.0, p, false); },
        response);
    EXPECT_LT(std::abs(WrapAngle(path.back().heading - 2.0)), 2.0 * p.heading_tolerance);
    EXPECT_LT(Distance(path.back().pos, {0.0, 0.0}), 1e-9);  // in place
  }
}

TEST(GoToPoseTest, ArrivesAtThePointFacingTheHeading) {
  const SkillParams p;
  for (const Response& response : {kIdeal, kEngineLike}) {
    TeamView v = MakeView();
    ClearOthers(v, kRobot);
    Place(v, kRobot, {-0.5, -0.3}, 0.0);
    const Vec2 target{0.2, 0.2};
    const double heading = 0.5 * kPi;
    auto path = RunSkill(
        v, kRobot, 420,
        [&](const TeamView& view) { return GoToPose(view, kRobot, target, heading, p); },
        response);
    EXPECT_LT(Distance(path.back().pos, target), 2.0 * p.position_tolerance);
    EXPECT_LT(std::abs(HeadingError(path.back().heading, heading, true)),
              2.0 * p.heading_tolerance);
  }
}

}  // namespace
}  // namespace pitchlab
