// Robot kinematics against the calibration targets in engine/body_params.h
// (engine/referee/RULES.md, Robot dynamics calibration): top speed 2.9 m/s, turn rate
// ~67 degrees per 1/60 s cycle,
// linear time constant ~17 cycles, angular ~4 cycles; tyres that grip sideways yet let
// a robot be pushed.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ParkedWorld;
using testing::ScriptedTeam;

// Home robot 1 at `pos` facing `heading`, driven with `cmd`; everyone else idle.
struct OneRobot {
  MatchConfig config;
  ScriptedTeam home, away;
  std::unique_ptr<Match> match;
  OneRobot(Vec2 pos, double heading, WheelCommand cmd) {
    config.half_duration = 60.0;
    config.referee.stalemate_time = 1000.0;  // no restarts in these tests
    home = ScriptedTeam([cmd](const TeamView&) {
      TeamCommand c;
      c.wheels[1] = cmd;
      return c;
    });
    match = std::make_unique<Match>(config, home, away, 1);
    WorldState w = ParkedWorld(config);
    w.robots[0][1].pos = pos;
    w.robots[0][1].heading = heading;
    match->SetWorldState(w);
  }
  const BodyState& robot() const { return match->world().robots[0][1]; }
};

TEST(Kinematics, StraightLineTopSpeedAndLinearTimeConstant) {
  OneRobot s({-1.0, 0.0}, 0.0, {2.9, 2.9});
  int tick_63 = -1;
  for (int tick = 1; tick <= 48; ++tick) {  // 0.8 s
    s.match->Step();
    if (tick_63 < 0 && s.robot().vel.Norm() >= 0.632 * 2.9) tick_63 = tick;
  }
  // League calibration: linear time constant ~17 cycles.
  EXPECT_NEAR(tick_63, 17, 2);
  const double speed = s.robot().vel.Norm();
  EXPECT_GT(speed, 0.92 * 2.9);  // 1 - e^{-48/17} = 94%
  EXPECT_LE(speed, 2.9 + 1e-3);
  EXPECT_NEAR(s.robot().pos.y, 0.0, 1e-3);  // straight
  EXPECT_NEAR(s.robot().heading, 0.0, 1e-3);
}

TEST(Kinematics, TurnRateAndAngularTimeConstant) {
  OneRobot s({0.0, 0.0}, 0.0, {-2.9, 2.9});
  int tick_63 = -1;
  const double w_max = 2.0 * 2.9 / 0.083;  // 69.9 rad/s
  for (int tick = 1; tick <= 30; ++tick) {
    s.match->Step();
    if (tick_63 < 0 && s.robot().angular_vel >= 0.632 * w_max) tick_63 = tick;
  }
  EXPECT_NEAR(tick_63, 4, 1);  // angular time constant ~4 cycles
  const double deg_per_cycle = s.robot().angular_vel / 60.0 * 180.0 / kPi;
  EXPECT_NEAR(deg_per_cycle, 67.0, 3.0);  // ~67 degrees per cycle
  EXPECT_LT(s.robot().pos.Norm(), 0.01);  // turning in place
}

TEST(Kinematics, DrivesBackwardsAsFastAsForwards) {
  OneRobot s({1.0, 0.0}, 0.0, {-2.9, -2.9});
  for (int tick = 0; tick < 48; ++tick) s.match->Step();
  EXPECT_LT(s.robot().vel.x, -0.92 * 2.9);
}

TEST(Kinematics, TyresGripSideways) {
  OneRobot s({0.0, 0.0}, 0.0, {0.0, 0.0});
  WorldState w = s.match->world();
  w.robots[0][1].vel = {0.0, 1.0};  // 1 m/s sideways, as after a knock
  s.match->SetWorldState(w);
  for (int tick = 0; tick < 6; ++tick) s.match->Step();  // 0.1 s
  EXPECT_LT(std::abs(s.robot().vel.y), 0.05);
  // The slide is short: at most v^2 / (2 mu g) plus a tick of travel.
  EXPECT_LT(std::abs(s.robot().pos.y), 1.0 / (2 * 9.81) + 1.0 / 60.0);
}

TEST(Kinematics, CanBePushed) {
  // Home robot 1 drives at top speed into the side of an idle away robot.
  MatchConfig config;
  config.referee.stalemate_time = 1000.0;
  ScriptedTeam home([](const TeamView&) {
    TeamCommand c;
    c.wheels[1] = {2.9, 2.9};
    return c;
  });
  ScriptedTeam away;
  Match match(config, home, away, 1);
  WorldState w = ParkedWorld(config);
  w.robots[0][1].pos = {-0.5, 0.0};
  w.robots[0][1].heading = 0.0;
  w.robots[1][1].pos = {-0.2, 0.0};
  w.robots[1][1].heading = kPi / 2;  // side-on to the pusher
  match.SetWorldState(w);
  for (int tick = 0; tick < 60; ++tick) match.Step();
  const Vec2 pushed = match.world().robots[1][1].pos;
  EXPECT_GT(pushed.x, -0.2 + 0.10);  // shoved more than 10 cm along +x
  // ...but its tyres resist: it moves slower than the pusher would alone.
  EXPECT_LT(pushed.x, -0.2 + 2.9 * 1.0);
}

TEST(Kinematics, IdleRobotPushedFromBehindRollsAtAboutHalfSpeed) {
  // DC-motor model: the idle robot's motors resist in proportion to its speed, the
  // pusher's drive falls with its speed; they meet near half the top speed.
  MatchConfig config;
  config.referee.stalemate_time = 1000.0;
  ScriptedTeam home([](const TeamView&) {
    TeamCommand c;
    c.wheels[1] = {2.9, 2.9};
    return c;
  });
  ScriptedTeam away;
  Match match(config, home, away, 1);
  WorldState w = ParkedWorld(config);
  w.robots[0][1].pos = {-1.0, 0.0};
  w.robots[1][1].pos = {-0.9, 0.0};  // same heading, just ahead
  match.SetWorldState(w);
  for (int tick = 0; tick < 60; ++tick) match.Step();
  const double v = match.world().robots[1][1].vel.x;
  EXPECT_NEAR(v, 1.45, 0.35);
}

}  // namespace
}  // namespace pitchlab
