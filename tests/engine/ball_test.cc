// The ball: constant rolling deceleration and restitution against walls and robots.
#include <gtest/gtest.h>

#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ParkedWorld;
using testing::ScriptedTeam;

struct BallStage {
  MatchConfig config;
  ScriptedTeam home, away;
  std::unique_ptr<Match> match;
  explicit BallStage(Vec2 pos, Vec2 vel) {
    config.referee.stalemate_time = 1000.0;
    match = std::make_unique<Match>(config, home, away, 1);
    WorldState w = ParkedWorld(config);
    w.ball = {pos, vel};
    match->SetWorldState(w);
  }
  const BallState& ball() const { return match->world().ball; }
};

TEST(Ball, RollsToAStopAtConstantDeceleration) {
  BallStage s({-0.8, 0.0}, {1.0, 0.0});
  for (int tick = 0; tick < 30; ++tick) s.match->Step();  // 0.5 s
  EXPECT_NEAR(s.ball().vel.x, 1.0 - 0.9 * 0.5, 0.01);
  for (int tick = 0; tick < 60; ++tick) s.match->Step();  // stopped by 1.11 s
  EXPECT_EQ(s.ball().vel.Norm(), 0.0);
  EXPECT_NEAR(s.ball().pos.x, -0.8 + 1.0 / (2 * 0.9), 0.01);  // v^2 / 2a
}

TEST(Ball, BouncesOffTheWallWithItsRestitution) {
  BallStage s({0.22, 0.6}, {0.0, 1.5});  // between the parked robots
  double max_y = -1.0;
  for (int tick = 0; tick < 20; ++tick) {
    s.match->Step();
    max_y = std::max(max_y, s.ball().pos.y);
  }
  EXPECT_LE(max_y, s.config.field.HalfWidth() - s.config.ball.radius + 0.005);
  EXPECT_LT(s.ball().vel.y, 0.0);  // coming back
  // Incoming speed at the wall ~1.5 - 0.9 * 0.19 s; out at restitution 0.6 of that,
  // minus the rolling loss since.
  const double v_in = 1.5 - 0.9 * (0.3 - s.config.ball.radius) / 1.45;
  EXPECT_NEAR(-s.ball().vel.y, 0.6 * v_in - 0.9 * (20 / 60.0 - 0.19), 0.12);
}

TEST(Ball, BouncesOffARobot) {
  MatchConfig config;
  config.referee.stalemate_time = 1000.0;
  ScriptedTeam home, away;
  Match match(config, home, away, 1);
  WorldState w = ParkedWorld(config);
  w.robots[0][1].pos = {0.3, 0.0};
  w.ball = {{0.0, 0.0}, {1.5, 0.0}};
  match.SetWorldState(w);
  for (int tick = 0; tick < 20; ++tick) match.Step();
  EXPECT_LT(match.world().ball.vel.x, -0.2);         // bounced back
  EXPECT_GT(match.world().robots[0][1].pos.x, 0.3);  // and nudged the robot
}

}  // namespace
}  // namespace pitchlab
