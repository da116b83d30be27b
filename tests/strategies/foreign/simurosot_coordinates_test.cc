// SimuroSot's inch/degree frame against pitchlab's metre/radian view: the constants of
// strategies/foreign/simurosot/README.md, round trips for both sides, bounds, codes and
// the wheel mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "strategies/foreign/simurosot/coordinates.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

using simurosot::FieldSide;
using simurosot::SideRule;
using simurosot::TeamColour;

constexpr double kInch = 0.0254;

TEST(SimuroSotCoordinatesTest, WallsAndGoalPostsLandOnLeagueConstants) {
  // Own side left: the view's own goal line is SimuroSot's left wall.
  const Vector3D own_goal = simurosot::ToInches({-1.10, 0.0}, FieldSide::kLeft);
  EXPECT_NEAR(own_goal.x, 6.8118, 1e-4);
  const Vector3D their_goal = simurosot::ToInches({1.10, 0.0}, FieldSide::kLeft);
  EXPECT_NEAR(their_goal.x, 93.4259, 1e-4);
  EXPECT_NEAR(simurosot::ToInches({0.0, -0.90}, FieldSide::kLeft).y, 6.3730, 1e-4);
  EXPECT_NEAR(simurosot::ToInches({0.0, 0.90}, FieldSide::kLeft).y, 77.2392, 1e-4);
  EXPECT_NEAR(simurosot::ToInches({0.0, -0.20}, FieldSide::kLeft).y, 33.9320, 1e-4);
  EXPECT_NEAR(simurosot::ToInches({0.0, 0.20}, FieldSide::kLeft).y, 49.6801, 1e-4);
  // The goal back walls of the inch constants are 10 cm behind the lines (to the
  // constants' rounding).
  EXPECT_NEAR(simurosot::ToInches({-1.20, 0.0}, FieldSide::kLeft).x, 2.8748, 1e-3);
  EXPECT_NEAR(simurosot::ToInches({1.20, 0.0}, FieldSide::kLeft).x, 97.3632, 1e-3);
  // Own side right: the view's own goal line is the right wall, its +y the bottom.
  EXPECT_NEAR(simurosot::ToInches({-1.10, 0.0}, FieldSide::kRight).x, 93.4259, 1e-4);
  EXPECT_NEAR(simurosot::ToInches({0.0, 0.90}, FieldSide::kRight).y, 6.3730, 1e-4);
  EXPECT_DOUBLE_EQ(simurosot::ToInches({0.3, 0.2}, FieldSide::kLeft).z, 0.0);
}

TEST(SimuroSotCoordinatesTest, CentimetresFromTheWallsAreTheFieldCoordinates) {
  // strategies/foreign/simurosot/README.md, Field constants: cm = (inches - left or
  // bottom wall) * 2.54.
  for (double x : {-1.1, -0.55, 0.0, 0.37, 1.1}) {
    for (double y : {-0.9, -0.2, 0.0, 0.45}) {
      const Vector3D in = simurosot::ToInches({x, y}, FieldSide::kLeft);
      EXPECT_NEAR((in.x - simurosot::kLeftWall) * 2.54, (x + 1.10) * 100.0, 1e-9);
      EXPECT_NEAR((in.y - simurosot::kBottomWall) * 2.54, (y + 0.90) * 100.0, 1e-9);
      const Vector3D r = simurosot::ToInches({x, y}, FieldSide::kRight);
      EXPECT_NEAR((r.x - simurosot::kLeftWall) * 2.54, (1.10 - x) * 100.0, 1e-9);
      EXPECT_NEAR((r.y - simurosot::kBottomWall) * 2.54, (0.90 - y) * 100.0, 1e-9);
    }
  }
}

TEST(SimuroSotCoordinatesTest, PositionsAndHeadingsRoundTripOnBothSides) {
  for (FieldSide side : {FieldSide::kLeft, FieldSide::kRight}) {
    for (int i = 0; i < 50; ++i) {
      const Vec2 p{-1.1 + 0.044 * i, 0.9 - 0.036 * i};
      const Vec2 back = simurosot::FromInches(simurosot::ToInches(p, side), side);
      EXPECT_NEAR(back.x, p.x, 1e-12);
      EXPECT_NEAR(back.y, p.y, 1e-12);
      const double h = WrapAngle(-3.1 + 0.127 * i);
      const double deg = simurosot::ToDegrees(h, side);
      EXPECT_GE(deg, -180.0);
      EXPECT_LT(deg, 180.0);
      EXPECT_NEAR(WrapAngle(simurosot::FromDegrees(deg, side) - h), 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(simurosot::ToDegrees(kPi / 2, FieldSide::kLeft), 90.0, 1e-12);
  EXPECT_NEAR(simurosot::ToDegrees(kPi / 2, FieldSide::kRight), -90.0, 1e-12);
  EXPECT_NEAR(simurosot::ToDegrees(0.0, FieldSide::kRight), -180.0, 1e-12);
  EXPECT_NEAR(simurosot::FromDegrees(45.0, FieldSide::kLeft), kPi / 4, 1e-12);
}

TEST(SimuroSotCoordinatesTest, TheRightSideIsTheViewTurnedHalfARound) {
  // A robot at view (0.5, 0.3) heading +x moves, one inch later, by +1 inch along its
  // SimuroSot heading on either side: both frames are rotations of the view.
  for (FieldSide side : {FieldSide::kLeft, FieldSide::kRight}) {
    const Vec2 p{0.5, 0.3};
    const double h = 0.4;
    const Vector3D a = simurosot::ToInches(p, side);
    const Vector3D b = simurosot::ToInches(p + UnitFromAngle(h) * kInch, side);
    const double deg = simurosot::ToDegrees(h, side) * kPi / 180.0;
    EXPECT_NEAR(b.x - a.x, std::cos(deg), 1e-9);
    EXPECT_NEAR(b.y - a.y, std::sin(deg), 1e-9);
  }
}

TEST(SimuroSotCoordinatesTest, BoundsAreTheInchConstantsTruncated) {
  const Bounds f = simurosot::FieldBounds();
  EXPECT_EQ(f.left, 6);
  EXPECT_EQ(f.right, 93);
  EXPECT_EQ(f.top, 77);
  EXPECT_EQ(f.bottom, 6);
  const Bounds g = simurosot::GoalBounds();
  EXPECT_EQ(g.left, 2);
  EXPECT_EQ(g.right, 97);
  EXPECT_EQ(g.top, 49);
  EXPECT_EQ(g.bottom, 33);
}

TEST(SimuroSotCoordinatesTest, GameStateAndWhosBallCodes) {
  EXPECT_EQ(simurosot::GameStateCode(GameState::kPlay), 0);
  EXPECT_EQ(simurosot::GameStateCode(GameState::kFreeBall), SIMUROSOT_FREE_BALL);
  EXPECT_EQ(simurosot::GameStateCode(GameState::kPlaceKick), SIMUROSOT_PLACE_KICK);
  EXPECT_EQ(simurosot::GameStateCode(GameState::kPenaltyKick), SIMUROSOT_PENALTY_KICK);
  EXPECT_EQ(simurosot::GameStateCode(GameState::kFreeKick), SIMUROSOT_FREE_KICK);
  EXPECT_EQ(simurosot::GameStateCode(GameState::kGoalKick), SIMUROSOT_GOAL_KICK);
  EXPECT_EQ(simurosot::WhosBallCode(RestartOwner::kAnyone, TeamColour::kBlue), 0);
  EXPECT_EQ(simurosot::WhosBallCode(RestartOwner::kUs, TeamColour::kBlue), 1);
  EXPECT_EQ(simurosot::WhosBallCode(RestartOwner::kThem, TeamColour::kBlue), 2);
  EXPECT_EQ(simurosot::WhosBallCode(RestartOwner::kUs, TeamColour::kYellow), 2);
  EXPECT_EQ(simurosot::WhosBallCode(RestartOwner::kThem, TeamColour::kYellow), 1);
}

TEST(SimuroSotCoordinatesTest, SidesPerHalf) {
  constexpr auto kBlue = simurosot::TeamColour::kBlue;
  constexpr auto kYellow = simurosot::TeamColour::kYellow;
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kLeft, 1, kBlue), FieldSide::kLeft);
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kRight, 0, kYellow), FieldSide::kRight);
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kHome, 0, kBlue), FieldSide::kLeft);
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kHome, 1, kBlue), FieldSide::kRight);
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kAway, 0, kBlue), FieldSide::kRight);
  EXPECT_EQ(simurosot::SideInHalf(SideRule::kAway, 1, kBlue), FieldSide::kLeft);
  // The simulator's convention: blue defends the right goal, yellow the left, in both
  // halves.
  for (int half : {0, 1}) {
    EXPECT_EQ(simurosot::SideInHalf(SideRule::kColour, half, kBlue), FieldSide::kRight);
    EXPECT_EQ(simurosot::SideInHalf(SideRule::kColour, half, kYellow), FieldSide::kLeft);
  }
  EXPECT_EQ(simurosot::ParseSideRule("colour", "t"), SideRule::kColour);
  EXPECT_EQ(simurosot::ParseSideRule("away", "t"), SideRule::kAway);
  EXPECT_THROW(simurosot::ParseSideRule("north", "t"), std::invalid_argument);
  EXPECT_THROW(simurosot::ParseTeamColour("red", "t"), std::invalid_argument);
}

TEST(SimuroSotCoordinatesTest, WheelUnitsMapLinearlyOntoTheTopSpeed) {
  const double max = 2.9;
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(125, max), max);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(-125, max), -max);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(62.5, max), max / 2);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(0, max), 0.0);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(400, max), max);  // clamped
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(-1e9, max), -max);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(std::numeric_limits<double>::quiet_NaN(), max),
                   0.0);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(std::numeric_limits<double>::infinity(), max),
                   0.0);
  EXPECT_DOUBLE_EQ(simurosot::WheelUnits(max, max), 125.0);
  EXPECT_DOUBLE_EQ(simurosot::WheelSpeed(simurosot::WheelUnits(1.3, max), max), 1.3);
}

TEST(SimuroSotCoordinatesTest, FillEnvironmentWritesTheWorldAndKeepsTheOutputs) {
  TeamView v = testing::ParkedView();
  v.us[2].pos = {0.25, -0.4};
  v.us[2].heading = 1.0;
  v.them[4].pos = {-0.7, 0.6};
  v.them[4].heading = -2.0;
  v.ball.pos = {0.1, 0.2};
  v.game_state = GameState::kGoalKick;
  v.restart_owner = RestartOwner::kThem;
  Environment env{};
  int user_data = 0;
  env.userData = &user_data;
  env.home[3].velocityLeft = 17.0;
  const Vector3D last{40.0, 50.0, 0.0};
  simurosot::FillEnvironment(v, FieldSide::kRight, TeamColour::kYellow, last, &env);
  const Vector3D r2 = simurosot::ToInches(v.us[2].pos, FieldSide::kRight);
  EXPECT_DOUBLE_EQ(env.home[2].pos.x, r2.x);
  EXPECT_DOUBLE_EQ(env.home[2].pos.y, r2.y);
  EXPECT_DOUBLE_EQ(env.home[2].rotation, simurosot::ToDegrees(1.0, FieldSide::kRight));
  EXPECT_DOUBLE_EQ(env.opponent[4].rotation,
                   simurosot::ToDegrees(-2.0, FieldSide::kRight));
  const Vector3D ball = simurosot::ToInches(v.ball.pos, FieldSide::kRight);
  EXPECT_DOUBLE_EQ(env.currentBall.pos.x, ball.x);
  EXPECT_DOUBLE_EQ(env.lastBall.pos.x, 40.0);
  EXPECT_DOUBLE_EQ(env.predictedBall.pos.x, 2 * ball.x - 40.0);
  EXPECT_DOUBLE_EQ(env.predictedBall.pos.y, 2 * ball.y - 50.0);
  EXPECT_EQ(env.fieldBounds.right, 93);
  EXPECT_EQ(env.goalBounds.top, 49);
  EXPECT_EQ(env.gameState, SIMUROSOT_GOAL_KICK);
  EXPECT_EQ(env.whosBall, SIMUROSOT_BLUE_BALL);  // theirs, and we are yellow
  EXPECT_EQ(env.userData, &user_data);
  EXPECT_DOUBLE_EQ(env.home[3].velocityLeft, 17.0);
}

}  // namespace
}  // namespace pitchlab
