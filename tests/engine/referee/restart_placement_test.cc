// PlaceForRestart: every restart kind, both halves, both field presets. Checks the
// league's placement rules, that bodies are inside the field and do not overlap, that
// velocities are zero, that the placement depends only on the call and the half, and
// that a placement never hands the referee an area foul.
#include "engine/referee/restart_placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/referee/referee.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::Scene;

struct Case {
  std::string preset;
  int half;
  Call call;
  std::string Label() const {
    return preset + " half " + std::to_string(half) + " " +
           RestartKindName(call.restart) + " team " + std::to_string(call.restart_team) +
           " spot (" + std::to_string(call.spot.x) + "," + std::to_string(call.spot.y) +
           ")";
  }
};

Call MakeCall(RestartKind restart, int team, Vec2 spot = {}) {
  Call call;
  call.restart = restart;
  call.restart_team = team;
  call.spot = spot;
  return call;
}

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const char* preset : {"mirosot", "vsss"}) {
    for (int half : {0, 1}) {
      for (RestartKind k :
           {RestartKind::kKickOff, RestartKind::kPenaltyKick, RestartKind::kGoalKick}) {
        for (int team : {kHome, kAway})
          cases.push_back({preset, half, MakeCall(k, team)});
      }
      for (Vec2 where :
           {Vec2{0.3, 0.2}, Vec2{-0.3, 0.2}, Vec2{0.3, -0.2}, Vec2{-0.3, -0.2}}) {
        cases.push_back({preset, half, MakeCall(RestartKind::kFreeBall, -1, where)});
      }
    }
  }
  return cases;
}

// A world whose bodies are all over the place and moving, to show the placement
// overwrites everything.
WorldState MessyWorld(int half) {
  WorldState w;
  w.half = half;
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      BodyState& b = w.robots[t][r];
      b.pos = {0.1 * r - 0.2 * t, 0.05 * r + 0.1 * t};
      b.heading = 0.3 * r + t;
      b.vel = {0.5, -0.25 * r};
      b.angular_vel = 1.0 + r;
    }
  }
  w.ball = {{0.7, -0.3}, {1.5, 0.5}};
  return w;
}

MatchConfig ConfigFor(const std::string& preset) {
  MatchConfig config;
  config.field = FieldPreset(preset);
  return config;
}

// Distance from `p` to the axis-aligned square at `c` with half side `h` (0 inside).
double DistanceToSquare(Vec2 p, Vec2 c, double h) {
  const double dx = std::max(std::abs(p.x - c.x) - h, 0.0);
  const double dy = std::max(std::abs(p.y - c.y) - h, 0.0);
  return std::hypot(dx, dy);
}

TEST(RestartPlacementTest, BodiesAtRestInsideTheFieldFacingTheOpponentsGoal) {
  for (const Case& c : AllCases()) {
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const FieldGeometry& f = config.field;
    const double h = 0.5 * config.robot.size;
    const double br = config.ball.radius;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    EXPECT_EQ(w.ball.vel, Vec2{});
    EXPECT_LE(std::abs(w.ball.pos.x) + br, f.HalfLength());
    EXPECT_LE(std::abs(w.ball.pos.y) + br, f.HalfWidth());
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        const BodyState& b = w.robots[t][r];
        SCOPED_TRACE("team " + std::to_string(t) + " robot " + std::to_string(r));
        EXPECT_EQ(b.vel, Vec2{});
        EXPECT_EQ(b.angular_vel, 0.0);
        EXPECT_EQ(b.heading, AttackSign(t, c.half) > 0 ? 0.0 : kPi);
        // The whole square inside the walls and clear of the corner triangles.
        for (double sx : {-1.0, 1.0}) {
          for (double sy : {-1.0, 1.0}) {
            const Vec2 corner = b.pos + Vec2{sx * h, sy * h};
            EXPECT_LE(std::abs(corner.x), f.HalfLength());
            EXPECT_TRUE(InsidePlayingVolume(f, corner));
          }
        }
      }
    }
  }
}

TEST(RestartPlacementTest, NoTwoBodiesOverlap) {
  for (const Case& c : AllCases()) {
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const double size = config.robot.size;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    std::vector<Vec2> robots;
    for (const auto& team : w.robots) {
      for (const BodyState& b : team) robots.push_back(b.pos);
    }
    for (size_t i = 0; i < robots.size(); ++i) {
      // Headings are 0 or pi, so the squares are axis-aligned.
      EXPECT_GE(DistanceToSquare(w.ball.pos, robots[i], 0.5 * size), config.ball.radius)
          << "robot " << i << " touches the ball";
      for (size_t j = i + 1; j < robots.size(); ++j) {
        const Vec2 d = robots[i] - robots[j];
        EXPECT_TRUE(std::abs(d.x) >= size || std::abs(d.y) >= size)
            << "robots " << i << " and " << j << " overlap";
      }
    }
  }
}

TEST(RestartPlacementTest, DependsOnlyOnTheCallAndTheHalf) {
  for (const Case& c : AllCases()) {
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    WorldState a = MessyWorld(c.half);
    WorldState b;
    b.half = c.half;
    PlaceForRestart(c.call, config, a);
    PlaceForRestart(c.call, config, b);
    EXPECT_EQ(a.ball.pos, b.ball.pos);
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        EXPECT_EQ(a.robots[t][r].pos, b.robots[t][r].pos);
        EXPECT_EQ(a.robots[t][r].heading, b.robots[t][r].heading);
      }
    }
  }
}

TEST(RestartPlacementTest, NeverCreatesAnAreaFoul) {
  for (const Case& c : AllCases()) {
    SCOPED_TRACE(c.Label());
    Scene s(c.half);
    s.config.field = FieldPreset(c.preset);
    PlaceForRestart(c.call, s.config, s.world);
    s.world.game_state = GameState::kPlay;  // as if play resumed at once
    s.HoldBall();
    const TickFacts facts = s.Facts();
    for (int t = 0; t < kTeams; ++t) {
      const AreaCounts counts = CountAreas(facts, t);
      EXPECT_LE(counts.own_goal_area, 1);
      EXPECT_LE(counts.own_penalty_area, 3);
      EXPECT_LE(counts.opponent_goal_area, 1);
    }
    Referee referee(s.config);
    for (int tick = 0; tick < s.config.referee.area_persistence_ticks + 5; ++tick) {
      const auto call = referee.Observe(facts);
      ASSERT_FALSE(call.has_value()) << CallKindName(call->kind);
    }
  }
}

// x of `p` in `team`'s frame (positive towards the goal it attacks).
double U(const WorldState& w, int team, Vec2 p) { return AttackSign(team, w.half) * p.x; }

TEST(RestartPlacementTest, KickOff) {
  for (const Case& c : AllCases()) {
    if (c.call.restart != RestartKind::kKickOff) continue;
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const FieldGeometry& f = config.field;
    const double h = 0.5 * config.robot.size;
    const double radius = f.centre_circle_radius;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    EXPECT_EQ(w.ball.pos, (Vec2{0.0, 0.0}));
    const int kicker = c.call.restart_team;
    for (int t = 0; t < kTeams; ++t) {
      const Rect own_goal_area = GoalArea(f, -AttackSign(t, c.half));
      EXPECT_TRUE(RobotInArea(own_goal_area, w.robots[t][0].pos, config.robot.size));
      int in_circle = 0;
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        const Vec2 p = w.robots[t][r].pos;
        EXPECT_LE(U(w, t, p) + h, 0.0) << "team " << t << " robot " << r;  // own half
        // Nearest point of the square to the centre, inside the circle or not.
        if (DistanceToSquare({0.0, 0.0}, p, h) < radius) ++in_circle;
      }
      EXPECT_EQ(in_circle, t == kicker ? 1 : 0) << "team " << t;
    }
    // The kicker's robot 1 right behind the ball.
    const Vec2 p1 = w.robots[kicker][1].pos;
    EXPECT_LT(U(w, kicker, p1), 0.0);
    EXPECT_EQ(p1.y, 0.0);
    EXPECT_LT(Distance(p1, w.ball.pos), 0.1);
  }
}

TEST(RestartPlacementTest, PenaltyKick) {
  for (const Case& c : AllCases()) {
    if (c.call.restart != RestartKind::kPenaltyKick) continue;
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const FieldGeometry& f = config.field;
    const double h = 0.5 * config.robot.size;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    const int kicker = c.call.restart_team;
    const int offender = Opponent(kicker);
    const int goal = -AttackSign(offender, c.half);
    EXPECT_EQ(w.ball.pos, PenaltySpot(f, goal));
    // The offender's goalkeeper with its back on its goal line, in the goal mouth.
    const Vec2 keeper = w.robots[offender][0].pos;
    EXPECT_NEAR(std::abs(keeper.x) + h, f.HalfLength(), 1e-12);
    EXPECT_EQ(keeper.x > 0, goal > 0);
    EXPECT_LE(std::abs(keeper.y) + h, f.HalfGoalWidth());
    // The kicker behind the ball, close to it.
    const Vec2 k = w.robots[kicker][1].pos;
    EXPECT_LT(U(w, kicker, k), U(w, kicker, w.ball.pos));
    EXPECT_LT(Distance(k, w.ball.pos), 0.1);
    // Everyone else wholly beyond the halfway line.
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        if ((t == offender && r == 0) || (t == kicker && r == 1)) continue;
        EXPECT_GE(-goal * w.robots[t][r].pos.x, h) << "team " << t << " robot " << r;
      }
    }
  }
}

TEST(RestartPlacementTest, GoalKick) {
  for (const Case& c : AllCases()) {
    if (c.call.restart != RestartKind::kGoalKick) continue;
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const FieldGeometry& f = config.field;
    const double h = 0.5 * config.robot.size;
    const double br = config.ball.radius;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    const int defender = c.call.restart_team;
    const int goal = -AttackSign(defender, c.half);
    const Rect goal_area = GoalArea(f, goal);
    const Rect inner{goal_area.min_x + br, goal_area.min_y + br, goal_area.max_x - br,
                     goal_area.max_y - br};
    EXPECT_TRUE(inner.Contains(w.ball.pos)) << "the whole ball in the goal area";
    const Vec2 keeper = w.robots[defender][0].pos;
    EXPECT_GT(std::abs(keeper.x), std::abs(w.ball.pos.x)) << "goalkeeper behind the ball";
    EXPECT_TRUE(RobotInArea(goal_area, keeper, config.robot.size));
    const Rect penalty_area = PenaltyArea(f, goal);
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        if (t == defender && r == 0) continue;
        EXPECT_EQ(penalty_area.OverlapWithSquare(w.robots[t][r].pos, h), 0.0)
            << "team " << t << " robot " << r;
      }
    }
  }
}

TEST(RestartPlacementTest, FreeBall) {
  for (const Case& c : AllCases()) {
    if (c.call.restart != RestartKind::kFreeBall) continue;
    SCOPED_TRACE(c.Label());
    const MatchConfig config = ConfigFor(c.preset);
    const FieldGeometry& f = config.field;
    const double h = 0.5 * config.robot.size;
    WorldState w = MessyWorld(c.half);
    PlaceForRestart(c.call, config, w);
    const Vec2 spot = FreeBallSpot(f, c.call.spot);
    EXPECT_EQ(w.ball.pos, spot);
    // The ball's quarter.
    const double sx = spot.x > 0 ? 1.0 : -1.0, sy = spot.y > 0 ? 1.0 : -1.0;
    const Rect quarter{
        std::min(0.0, sx * f.HalfLength()), std::min(0.0, sy * f.HalfWidth()),
        std::max(0.0, sx * f.HalfLength()), std::max(0.0, sy * f.HalfWidth())};
    for (int t = 0; t < kTeams; ++t) {
      const Vec2 contester = w.robots[t][1].pos;
      EXPECT_NEAR(std::abs(contester.x - spot.x), 0.25, 1e-12);
      EXPECT_EQ(contester.y, spot.y);
      // On its own goal's side of the ball.
      EXPECT_LT(U(w, t, contester), U(w, t, spot));
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        if (r == 1) continue;
        EXPECT_EQ(quarter.OverlapWithSquare(w.robots[t][r].pos, h), 0.0)
            << "team " << t << " robot " << r << " in the ball's quarter";
      }
      // Goalkeepers stay in front of their goals.
      const Rect own_goal_area = GoalArea(f, -AttackSign(t, c.half));
      EXPECT_TRUE(RobotInArea(own_goal_area, w.robots[t][0].pos, config.robot.size));
    }
  }
}

TEST(RestartPlacementTest, NoneLeavesTheWorldAlone) {
  const MatchConfig config;
  WorldState w = MessyWorld(1);
  const WorldState before = w;
  PlaceForRestart(MakeCall(RestartKind::kNone, -1), config, w);
  EXPECT_EQ(w.ball.pos, before.ball.pos);
  EXPECT_EQ(w.ball.vel, before.ball.vel);
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      EXPECT_EQ(w.robots[t][r].pos, before.robots[t][r].pos);
      EXPECT_EQ(w.robots[t][r].vel, before.robots[t][r].vel);
    }
  }
}

TEST(RestartPlacementTest, RestartsForATeamNeedATeam) {
  const MatchConfig config;
  WorldState w;
  for (RestartKind k :
       {RestartKind::kKickOff, RestartKind::kPenaltyKick, RestartKind::kGoalKick}) {
    EXPECT_THROW(PlaceForRestart(MakeCall(k, -1), config, w), std::invalid_argument);
    EXPECT_THROW(PlaceForRestart(MakeCall(k, 2), config, w), std::invalid_argument);
  }
}

}  // namespace
}  // namespace pitchlab
