// Box2D's continuous collision is off (engine/physics_world.h); adaptive sub-steps must
// keep the ball from ever passing through a wall, a goal post or a robot, even well
// above the top speed a kick can give it ((1 + e) * 2.9 + 2.9 m/s of closing ~ 7.5 m/s).
#include <gtest/gtest.h>

#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ParkedWorld;
using testing::ScriptedTeam;

struct Shot {
  const char* what;
  Vec2 from;
  Vec2 vel;
};

class BallNeverTunnels : public ::testing::TestWithParam<double> {};

// Ball inside the walls (or inside a goal box): its surface may overlap a wall by at
// most the sub-step closing limit (plus Box2D's slop), never more.
bool BallInside(const FieldGeometry& f, Vec2 p, double r, double max_overlap) {
  const double m = r - max_overlap;
  for (Vec2 d : {Vec2{m, 0}, Vec2{-m, 0}, Vec2{0, m}, Vec2{0, -m}, Vec2{m, m} * 0.7071,
                 Vec2{m, -m} * 0.7071, Vec2{-m, m} * 0.7071, Vec2{-m, -m} * 0.7071}) {
    if (!InsidePlayingVolume(f, p + d)) return false;
  }
  return true;
}

TEST_P(BallNeverTunnels, ThroughWallsAndPosts) {
  const double speed = GetParam();
  const MatchConfig config;
  const FieldGeometry& f = config.field;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoalWidth();
  const std::vector<Shot> shots = {
      {"side wall", {0.0, 0.0}, {0.0, 1.0}},
      {"end wall beside the goal", {0.0, 0.5}, {1.0, 0.0}},
      {"goal post end (near corner)", {hl - 0.5, hg + 0.01}, {1.0, 0.0}},
      {"post corner, glancing", {hl - 0.4, hg + 0.3}, Vec2{1.0, -0.75}.Normalized()},
      {"goal back wall", {0.0, 0.0}, {1.0, 0.0}},
      {"goal side wall from inside the mouth",
       {hl - 0.3, 0.0},
       Vec2{1.0, 0.9}.Normalized()},
      {"corner triangle", {hl - 0.6, hw - 0.6}, Vec2{1.0, 1.0}.Normalized()},
  };
  for (const Shot& shot : shots) {
    MatchConfig c = config;
    c.referee.stalemate_time = 1000.0;
    ScriptedTeam home, away;
    Match match(c, home, away, 1);
    WorldState w = ParkedWorld(c);
    for (auto& team : w.robots) {  // robots out of the ball's way, behind the goal lines
      for (int r = 0; r < kRobotsPerTeam; ++r) team[r].pos.x = -0.8 + 0.1 * r;
    }
    w.ball = {shot.from, shot.vel * speed};
    match.SetWorldState(w);
    for (int tick = 0; tick < 90; ++tick) {
      match.Step();
      ASSERT_TRUE(BallInside(f, match.world().ball.pos, c.ball.radius,
                             c.max_closing_per_substep + 0.001))
          << shot.what << " at " << speed << " m/s: ball at (" << match.world().ball.pos.x
          << ", " << match.world().ball.pos.y << ") on tick " << tick;
      if (match.world().game_state != GameState::kPlay) break;  // a goal: placed again
    }
  }
}

TEST_P(BallNeverTunnels, ThroughARobot) {
  const double speed = GetParam();
  for (double robot_speed : {0.0, 2.9}) {
    for (double heading : {0.0, kPi / 4}) {
      MatchConfig c;
      c.referee.stalemate_time = 1000.0;
      ScriptedTeam home([robot_speed](const TeamView&) {
        TeamCommand cmd;
        cmd.wheels[2] = {-robot_speed, -robot_speed};  // drives towards -x, at the ball
        return cmd;
      });
      ScriptedTeam away;
      Match match(c, home, away, 1);
      WorldState w = ParkedWorld(c);
      w.robots[0][2].pos = {0.2, 0.0};
      w.robots[0][2].heading = heading;
      w.robots[0][2].vel = UnitFromAngle(heading) * -robot_speed;
      w.ball = {{-0.3, 0.0}, {speed, 0.0}};
      match.SetWorldState(w);
      for (int tick = 0; tick < 30; ++tick) {
        match.Step();
        if (match.world().game_state != GameState::kPlay) break;  // bounced into a goal
        const Vec2 ball = match.world().ball.pos;
        const BodyState& robot = match.world().robots[0][2];
        // Distance from the ball's centre to the robot's square, in the robot's frame.
        const Vec2 local = (ball - robot.pos).Rotated(-robot.heading);
        const double h = 0.5 * c.robot.size;
        const double dx = std::max(std::abs(local.x) - h, 0.0);
        const double dy = std::max(std::abs(local.y) - h, 0.0);
        const double gap = (dx == 0.0 && dy == 0.0) ? -1.0 : std::hypot(dx, dy);
        ASSERT_GE(gap, c.ball.radius - c.max_closing_per_substep - 0.001)
            << "robot " << robot_speed << " m/s, heading " << heading << ", ball "
            << speed << " m/s, tick " << tick;
      }
    }
  }
}

// Control: without the adaptive sub-steps (one Box2D step per 1/60 s, continuous
// collision off) a 10 m/s ball does sink deep into a robot, so the checks above can fail.
TEST(BallTunnelsWithoutAdaptiveSubsteps, Control) {
  MatchConfig c;
  c.referee.stalemate_time = 1000.0;
  c.max_substeps = 1;
  ScriptedTeam home, away;
  Match match(c, home, away, 1);
  WorldState w = ParkedWorld(c);
  w.robots[0][2].pos = {0.2, 0.0};
  w.ball = {{-0.3, 0.0}, {10.0, 0.0}};
  match.SetWorldState(w);
  double min_gap = 1.0;
  for (int tick = 0; tick < 10; ++tick) {
    match.Step();
    const double dx = match.world().robots[0][2].pos.x - match.world().ball.pos.x;
    min_gap = std::min(min_gap, dx - 0.5 * c.robot.size);
  }
  EXPECT_LT(min_gap, c.ball.radius - c.max_closing_per_substep - 0.001);
}

INSTANTIATE_TEST_SUITE_P(Speeds, BallNeverTunnels, ::testing::Values(3.0, 6.0, 10.0));

}  // namespace
}  // namespace pitchlab
