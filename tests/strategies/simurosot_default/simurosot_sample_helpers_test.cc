// The SimuroSot sample team's helpers (strategies/simurosot_default/sample_motion.h and
// sample_roles.h) on hand-made SimuroSot environments: inches, degrees, wheel units.
#include <gtest/gtest.h>

#include <cmath>

#include "strategies/foreign/simurosot/coordinates.h"
#include "strategies/simurosot_default/sample_motion.h"
#include "strategies/simurosot_default/sample_roles.h"

namespace pitchlab {
namespace {

using sample_team::SampleParams;

// An environment with the simulator's bounds and a ball at rest at (x, y) (inches).
Environment EnvWithBall(double x, double y) {
  Environment env{};
  env.fieldBounds = simurosot::FieldBounds();
  env.goalBounds = simurosot::GoalBounds();
  env.currentBall.pos = {x, y, 0};
  env.lastBall.pos = env.currentBall.pos;
  env.predictedBall.pos = env.currentBall.pos;
  return env;
}

Robot RobotAt(double x, double y, double rotation) {
  Robot r{};
  r.pos = {x, y, 0};
  r.rotation = rotation;
  return r;
}

TEST(SampleMotionTest, PositionDrivesForwardsToATargetAhead) {
  const SampleParams p;
  Robot r = RobotAt(50, 40, 0);
  sample_team::Position(&r, 70, 40, p);
  EXPECT_GT(r.velocityLeft, 0);
  EXPECT_DOUBLE_EQ(r.velocityLeft, r.velocityRight);  // facing it: no turn
  // 20 in away the ramp is saturated: vc * (1 - 0.3).
  EXPECT_NEAR(r.velocityLeft, p.goto_speed * (1.0 - p.goto_ramp_offset), 1e-6);
}

TEST(SampleMotionTest, PositionReversesWhenTheTargetIsBehind) {
  const SampleParams p;
  Robot r = RobotAt(50, 40, 0);
  sample_team::Position(&r, 30, 40, p);
  EXPECT_LT(r.velocityLeft, 0);
  EXPECT_DOUBLE_EQ(r.velocityLeft, r.velocityRight);  // back end faces it exactly
  // Behind and a little to the left (y up): the back end must swing left, i.e. the
  // robot turns clockwise: left wheel faster (less negative)... check the sense.
  Robot s = RobotAt(50, 40, 0);
  sample_team::Position(&s, 30, 45, p);
  EXPECT_LT(s.velocityLeft + s.velocityRight, 0);  // still reversing
  EXPECT_GT(s.velocityLeft, s.velocityRight);      // clockwise: the back swings to +y
}

TEST(SampleMotionTest, PositionTurnsInPlaceForATargetToTheSide) {
  const SampleParams p;
  Robot r = RobotAt(50, 40, 0);
  sample_team::Position(&r, 50, 60, p);  // 90 degrees to the left
  EXPECT_NEAR(r.velocityRight, p.goto_spin_gain * 90.0, 1e-9);
  EXPECT_NEAR(r.velocityLeft, -p.goto_spin_gain * 90.0, 1e-9);
}

TEST(SampleMotionTest, PositionTurnGainFollowsTheDistanceBands) {
  const SampleParams p;
  // 10 degrees of error at 60 in (band 2) and at 10 in (closest band).
  const double e = 10.0;
  Robot far = RobotAt(0, 0, -e);
  sample_team::Position(&far, 60, 0, p);
  EXPECT_NEAR(far.velocityRight - far.velocityLeft, 2 * p.goto_gain2 * e, 1e-9);
  Robot near = RobotAt(0, 0, -e);
  sample_team::Position(&near, 10, 0, p);
  EXPECT_NEAR(near.velocityRight - near.velocityLeft, 2 * p.goto_gain5 * e, 1e-9);
  Robot nearly_there = RobotAt(0, 0, -e);
  sample_team::Position(&nearly_there, 3, 0, p);
  EXPECT_NEAR(nearly_there.velocityRight - nearly_there.velocityLeft,
              2 * p.goto_near_gain * e, 1e-9);
}

TEST(SampleMotionTest, AngleTurnsTheShortWayToEitherEndAndStopsInItsDeadBand) {
  const SampleParams p;
  Robot r = RobotAt(50, 40, 0);
  sample_team::Angle(&r, 60, p);  // wide band, anticlockwise
  EXPECT_NEAR(r.velocityRight, p.turn_wide_gain * 60, 1e-9);
  EXPECT_NEAR(r.velocityLeft, -p.turn_wide_gain * 60, 1e-9);
  sample_team::Angle(&r, -30, p);  // narrow band, clockwise
  EXPECT_NEAR(r.velocityRight, -p.turn_narrow_gain * 30, 1e-9);
  EXPECT_NEAR(r.velocityLeft, p.turn_narrow_gain * 30, 1e-9);
  sample_team::Angle(&r, 120, p);  // the back end is 60 degrees off: clockwise
  EXPECT_LT(r.velocityRight, 0);
  EXPECT_GT(r.velocityLeft, 0);
  sample_team::Angle(&r, 170, p);  // the back end is within the dead band
  EXPECT_EQ(r.velocityLeft, 0);
  EXPECT_EQ(r.velocityRight, 0);
}

TEST(SampleMotionTest, PredictBallExtrapolatesOneStep) {
  Environment env = EnvWithBall(50, 40);
  env.lastBall.pos = {48, 41, 0};
  sample_team::PredictBall(&env);
  EXPECT_DOUBLE_EQ(env.predictedBall.pos.x, 52);
  EXPECT_DOUBLE_EQ(env.predictedBall.pos.y, 39);
}

TEST(SampleMotionTest, NearBound2SlowsForwardMotionNearWalls) {
  const SampleParams p;
  const Environment env = EnvWithBall(50, 40);
  // Near the top, heading up: forward speeds divided by 3, reversing untouched.
  Robot r = RobotAt(50, env.fieldBounds.top - 5, 90);
  sample_team::NearBound2(&r, 90, -60, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 30);
  EXPECT_DOUBLE_EQ(r.velocityRight, -60);
  // Near the top but heading along it: no change.
  r.rotation = 0;
  sample_team::NearBound2(&r, 90, 90, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 90);
  // Near the bottom heading down.
  r = RobotAt(50, env.fieldBounds.bottom + 5, -90);
  sample_team::NearBound2(&r, 90, 90, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 30);
  // Near the left or right bound, whatever the heading: halved.
  r = RobotAt(env.fieldBounds.right - 5, 40, 180);
  sample_team::NearBound2(&r, 80, 80, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityRight, 40);
  r = RobotAt(env.fieldBounds.left + 5, 40, 0);
  sample_team::NearBound2(&r, 80, 60, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 40);
  EXPECT_DOUBLE_EQ(r.velocityRight, 30);
  // In the open: unchanged.
  r = RobotAt(50, 40, 90);
  sample_team::NearBound2(&r, 80, 60, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 80);
}

TEST(SampleRolesTest, Attack2AimsBehindTheBallAndDrivesWhenFacingTheAim) {
  const SampleParams p;
  const Environment env = EnvWithBall(50, 40);
  // Not level with the ball: the aim point is attack_aim_offset behind it (+x).
  const double aim = sample_team::DirectionDegrees(40, 60, 50 + p.attack_aim_offset, 40);
  Robot r = RobotAt(40, 60, aim);
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, p.attack_speed);
  EXPECT_DOUBLE_EQ(r.velocityRight, p.attack_speed);
  // Facing the ball itself it is 10 degrees to the right of the aim: steers left.
  r.rotation = sample_team::DirectionDegrees(40, 60, 50, 40);
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, p.attack_speed - p.attack_steer);
  EXPECT_DOUBLE_EQ(r.velocityRight, p.attack_speed);
  // Level with the ball and behind it (x larger): aims at the ball itself.
  Robot behind = RobotAt(60, 42, sample_team::DirectionDegrees(60, 42, 50, 40));
  sample_team::Attack2(&behind, &env, p);
  EXPECT_DOUBLE_EQ(behind.velocityLeft, behind.velocityRight);
}

TEST(SampleRolesTest, Attack2PivotsTowardsAnAimFarOffItsHeading) {
  const SampleParams p;
  const Environment env = EnvWithBall(50, 40);
  Robot r = RobotAt(60, 40, 90);  // the ball is at 180: turn anticlockwise by 90
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 0);
  EXPECT_DOUBLE_EQ(r.velocityRight, 90);
  r.rotation = -90;  // now clockwise
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, 90);
  EXPECT_DOUBLE_EQ(r.velocityRight, 0);
}

TEST(SampleRolesTest, Attack2ClampsItsTargetOffTheWalls) {
  const SampleParams p;
  // Ball reported beyond the top-right bounds: the target is pulled inside first.
  const Environment env = EnvWithBall(95, 80);
  const double tx = env.fieldBounds.right - p.attack_margin_x;
  const double ty = env.fieldBounds.top - p.attack_margin_y;
  Robot r = RobotAt(70, 50,
                    sample_team::DirectionDegrees(70, 50, tx + p.attack_aim_offset, ty));
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, p.attack_speed);
  EXPECT_DOUBLE_EQ(r.velocityRight, p.attack_speed);
}

TEST(SampleRolesTest, Attack2WaitsOutsideTheOwnGoalArea) {
  SampleParams p;
  // The ball in the own (right) goal area; the chaser faces it from the field.
  const Environment env = EnvWithBall(91, 41.8);
  Robot r = RobotAt(50, 41.8, 0);
  sample_team::Attack2(&r, &env, p);
  // It goes to the area's edge (clearance included) with Position(), which slows down.
  const double edge = SIMUROSOT_FRIGHTX - p.goal_area_depth - p.attack_area_clearance;
  Robot expected = RobotAt(50, 41.8, 0);
  sample_team::Position(&expected, edge, 41.8, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, expected.velocityLeft);
  EXPECT_DOUBLE_EQ(r.velocityRight, expected.velocityRight);
  EXPECT_LT(r.velocityLeft, p.attack_speed);
  // At the edge it turns to face the ball and waits there.
  Robot waiting = RobotAt(edge + 1.0, 44.0, 30.0);
  sample_team::Attack2(&waiting, &env, p);
  Robot turning = waiting;
  const double ball_x =
      env.fieldBounds.right - p.attack_margin_x;  // clamped off the wall
  sample_team::Angle(&turning,
                     sample_team::DirectionDegrees(edge + 1.0, 44.0, ball_x, 41.8), p);
  EXPECT_DOUBLE_EQ(waiting.velocityLeft, turning.velocityLeft);
  EXPECT_DOUBLE_EQ(waiting.velocityRight, turning.velocityRight);
  EXPECT_DOUBLE_EQ(waiting.velocityLeft + waiting.velocityRight, 0.0);  // in place
  // The goalkeeper clearing a goal kick may go in; so does the sample's own chaser,
  // at full speed.
  sample_team::Attack2(&r, &env, p, /*may_enter_own_goal_area=*/true);
  EXPECT_DOUBLE_EQ(r.velocityLeft, p.attack_speed);
  p.avoid_own_goal_area = false;
  sample_team::Attack2(&r, &env, p);
  EXPECT_DOUBLE_EQ(r.velocityLeft, p.attack_speed);
  // A ball at the side of the area is chased as usual.
  const Environment wide =
      EnvWithBall(91, 41.8 + 0.5 * p.goal_area_width + p.attack_area_clearance + 2);
  p.avoid_own_goal_area = true;
  Robot s = RobotAt(70, wide.currentBall.pos.y - 10, 0);
  s.rotation = sample_team::DirectionDegrees(70, s.pos.y, 90 + p.attack_aim_offset,
                                             wide.currentBall.pos.y);
  sample_team::Attack2(&s, &wide, p);
  EXPECT_DOUBLE_EQ(s.velocityLeft, p.attack_speed);
}

TEST(SampleRolesTest, RobotOneOrTheGoalkeeperTakesOurRestarts) {
  SampleParams p;
  Environment env = EnvWithBall(50, 40);
  env.gameState = SIMUROSOT_PLAY_ON;
  EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), -1);
  env.gameState = SIMUROSOT_FREE_BALL;
  env.whosBall = SIMUROSOT_ANYONES_BALL;
  EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), 1);
  for (long state : {SIMUROSOT_PLACE_KICK, SIMUROSOT_PENALTY_KICK, SIMUROSOT_FREE_KICK}) {
    env.gameState = state;
    env.whosBall = SIMUROSOT_BLUE_BALL;
    EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), 1) << state;
    env.whosBall = SIMUROSOT_YELLOW_BALL;
    EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), -1) << state;
    EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_YELLOW_BALL, p), 1) << state;
  }
  env.gameState = SIMUROSOT_GOAL_KICK;  // the goalkeeper's
  env.whosBall = SIMUROSOT_BLUE_BALL;
  EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), 0);
  EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_YELLOW_BALL, p), -1);
  env.gameState = SIMUROSOT_PENALTY_KICK;
  p.restart_kicker = false;
  EXPECT_EQ(sample_team::RestartTaker(&env, SIMUROSOT_BLUE_BALL, p), -1);
}

TEST(SampleRolesTest, TheGoalkeeperMeetsTheOpponentsPenaltyAtTheBall) {
  SampleParams p;
  Environment env = EnvWithBall(80, 45);
  env.lastBall.pos = {81, 46, 0};  // PlayDefaultTeam predicts (79, 44)
  env.gameState = SIMUROSOT_PENALTY_KICK;
  env.home[0] = RobotAt(90, 41.8, 270);
  Robot expected = env.home[0];
  sample_team::Position(&expected, 79, 44, p);  // the sample's MoonAttack(home[0])
  for (long whos : {SIMUROSOT_YELLOW_BALL, SIMUROSOT_BLUE_BALL, SIMUROSOT_ANYONES_BALL}) {
    for (bool meets : {true, false}) {
      p.keeper_meets_penalty = meets;
      env.whosBall = whos;
      const bool theirs = whos == SIMUROSOT_YELLOW_BALL;
      EXPECT_EQ(sample_team::KeeperMeetsPenalty(&env, SIMUROSOT_BLUE_BALL, p),
                meets && theirs)
          << whos << " " << meets;
      Environment played = env;
      sample_team::PlayDefaultTeam(&played, SIMUROSOT_BLUE_BALL, p);
      const bool at_ball = played.home[0].velocityLeft == expected.velocityLeft &&
                           played.home[0].velocityRight == expected.velocityRight;
      EXPECT_EQ(at_ball, meets && theirs) << whos << " " << meets;
    }
  }
  env.gameState = SIMUROSOT_PLAY_ON;  // only at a penalty kick
  env.whosBall = SIMUROSOT_YELLOW_BALL;
  p.keeper_meets_penalty = true;
  EXPECT_FALSE(sample_team::KeeperMeetsPenalty(&env, SIMUROSOT_BLUE_BALL, p));
}

TEST(SampleRolesTest, ShuttleDrivesTowardsTheBallWithinItsBand) {
  const SampleParams p;
  const double top = simurosot::FieldBounds().top;
  // Facing -90 (forward = -y): ball above the robot -> reverse (towards +y).
  Environment env = EnvWithBall(80, 45);
  Robot r = RobotAt(90, 38, -90);
  double vl = 0, vr = 0;
  sample_team::Shuttle(&r, &env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  EXPECT_DOUBLE_EQ(vl, -p.shuttle_speed);
  EXPECT_DOUBLE_EQ(vr, -p.shuttle_speed);
  // Ball below: forwards.
  env.currentBall.pos.y = 30;
  sample_team::Shuttle(&r, &env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  EXPECT_DOUBLE_EQ(vl, p.shuttle_speed);
  // Ball far below the goal mouth but the robot at the band's end: it stops there.
  env.currentBall.pos.y = 10;
  r.pos.y = top - p.keeper_high;
  sample_team::Shuttle(&r, &env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  EXPECT_DOUBLE_EQ(vl, 0);
  // Beyond it: back into the band.
  r.pos.y = top - p.keeper_high - 1;
  sample_team::Shuttle(&r, &env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  EXPECT_DOUBLE_EQ(vl, -p.shuttle_speed);
  // Level with the ball: still; turned 10 degrees anticlockwise: the left wheel
  // corrects (clockwise).
  env.currentBall.pos.y = 40;
  r = RobotAt(90, 40.5, -80);
  sample_team::Shuttle(&r, &env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  EXPECT_NEAR(vl, p.shuttle_heading_gain * 10, 1e-9);
  EXPECT_DOUBLE_EQ(vr, 0);
}

}  // namespace
}  // namespace pitchlab
