// Robot against robot under the sub-step policy (engine/physics_world.h): two robots may
// close by up to max_robot_closing_per_substep in one sub-step, so they may overlap by
// about that much for a moment, never pass through each other; and a robot that stands
// still goes to sleep in Box2D, yet a ball or a robot that hits it moves it at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ParkedWorld;
using testing::ScriptedTeam;

// How deep two robots' squares overlap (m; 0 when apart), by separating axes.
double Overlap(const BodyState& a, const BodyState& b, double size) {
  const double h = 0.5 * size;
  auto corners = [h](const BodyState& s) {
    std::array<Vec2, 4> c{};
    const Vec2 u = UnitFromAngle(s.heading), v{-u.y, u.x};
    int i = 0;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) c[i++] = s.pos + u * (sx * h) + v * (sy * h);
    }
    return c;
  };
  const std::array<Vec2, 4> ca = corners(a), cb = corners(b);
  double depth = 1e9;
  for (const BodyState* s : {&a, &b}) {
    const Vec2 u = UnitFromAngle(s->heading);
    for (const Vec2 axis : {u, Vec2{-u.y, u.x}}) {
      auto extent = [axis](const std::array<Vec2, 4>& corners) {  // {lo, hi} along axis
        double lo = 1e9, hi = -1e9;
        for (const Vec2 p : corners)
          lo = std::min(lo, p.Dot(axis)), hi = std::max(hi, p.Dot(axis));
        return std::array<double, 2>{lo, hi};
      };
      const std::array<double, 2> ea = extent(ca), eb = extent(cb);
      depth = std::min(depth, std::min(ea[1], eb[1]) - std::max(ea[0], eb[0]));
    }
  }
  return std::max(0.0, depth);
}

// Robot a starts at (-0.3, 0) heading along +x at top speed; robot b at (0.3, offset_y)
// with heading_b, driving at top speed along it or standing.
struct Crash {
  const char* what;
  double heading_b;  // (rad)
  double offset_y;   // (m)
  bool b_drives;
};

// Deepest overlap of two robots driven at each other at top wheel speed for 40 ticks
// (Box2D's polygon skin keeps touching squares about a millimetre apart, so touching is
// 0) and their closest centres. Passing through each other would show as a deep overlap
// at the end of some tick: at 5.8 m/s of closing a robot covers 97 mm a tick, less than
// the 150 mm it would take to jump clean past another.
struct CrashResult {
  double max_overlap = 0.0;
  double min_centre_distance = 1e9;
};

CrashResult PlayCrash(const MatchConfig& c, const Crash& crash) {
  const double v = c.robot.max_wheel_speed;
  auto drive = [v](int robot, double sign) {
    return [v, robot, sign](const TeamView&) {
      TeamCommand cmd;
      cmd.wheels[robot] = {sign * v, sign * v};
      return cmd;
    };
  };
  ScriptedTeam home(drive(2, 1.0)), away(drive(2, crash.b_drives ? 1.0 : 0.0));
  Match match(c, home, away, 1);
  WorldState w = ParkedWorld(c);
  w.robots[0][2].pos = {-0.3, 0.0};
  w.robots[0][2].heading = 0.0;
  w.robots[0][2].vel = {v, 0.0};
  w.robots[1][2].pos = {0.3, crash.offset_y};
  w.robots[1][2].heading = crash.heading_b;
  w.robots[1][2].vel = crash.b_drives ? UnitFromAngle(crash.heading_b) * v : Vec2{};
  match.SetWorldState(w);
  CrashResult result;
  for (int tick = 0; tick < 40; ++tick) {
    match.Step();
    const BodyState& a = match.world().robots[0][2];
    const BodyState& b = match.world().robots[1][2];
    result.max_overlap = std::max(result.max_overlap, Overlap(a, b, c.robot.size));
    result.min_centre_distance =
        std::min(result.min_centre_distance, Distance(a.pos, b.pos));
  }
  return result;
}

const Crash kCrashes[] = {
    {"head on", kPi, 0.0, true},
    {"glancing", kPi, 0.05, true},
    {"into a standing robot's corner", kPi / 4, 0.0, false},
    {"into a standing robot's face", kPi / 2, 0.0, false},
};

TEST(RobotsNeverPassThrough, HeadOnAtTopSpeedTheyOverlapByAtMostTheirLimit) {
  const MatchConfig c;
  for (const Crash& crash : kCrashes) {
    const CrashResult r = PlayCrash(c, crash);
    // Box2D's slop and skin add a little to what one sub-step can close.
    EXPECT_LE(r.max_overlap, c.max_robot_closing_per_substep + 0.003) << crash.what;
    EXPECT_LT(r.min_centre_distance, std::sqrt(2.0) * c.robot.size + 0.005)
        << crash.what << ": they should have met";
  }
}

// Control: one Box2D step per 1/60 s (5.8 m/s of closing is 97 mm a step, more than a
// robot's width) lets them sink far deeper, so the check above can fail.
TEST(RobotsNeverPassThrough, ControlWithoutSubSteps) {
  MatchConfig c;
  c.max_substeps = 1;
  double deepest = 0.0;
  for (const Crash& crash : kCrashes)
    deepest = std::max(deepest, PlayCrash(c, crash).max_overlap);
  EXPECT_GT(deepest, MatchConfig{}.max_robot_closing_per_substep + 0.003);
}

// A robot told to stand still comes to rest and Box2D puts it to sleep (after 0.5 s at
// rest); a ball that reaches it later must still bounce off it and push it, as off a
// robot that is awake. (Setting a world state wakes every body, so the ball is rolled
// from afar: it arrives after about 0.8 s.)
TEST(SleepingRobot, IsHitAndPushedLikeAnAwakeOne) {
  MatchConfig c;
  c.referee.stalemate_time = 1000.0;
  ScriptedTeam home, away;  // every command zero
  Match match(c, home, away, 1);
  WorldState w = ParkedWorld(c);
  w.robots[0][2].pos = {0.8, 0.0};
  w.ball = {{-0.9, 0.0}, {2.5, 0.0}};
  match.SetWorldState(w);
  const double x_before = w.robots[0][2].pos.x;
  int first_bounce = -1;
  for (int tick = 0; tick < 90 && first_bounce < 0; ++tick) {
    match.Step();
    if (match.world().ball.vel.x < 0.0) first_bounce = tick;
  }
  ASSERT_GE(first_bounce, 36) << "the ball must arrive after the robot fell asleep";
  for (int tick = 0; tick < 20; ++tick) match.Step();
  EXPECT_GT(match.world().robots[0][2].pos.x, x_before + 0.001);
}

}  // namespace
}  // namespace pitchlab
