// Scripted positions for the referee's tests: a WorldState and the TickFacts of one
// tick, built by hand. A Scene starts "quiet": play on, every robot parked in its own
// half well outside every area, the ball rolling in midfield (not still) and untouched,
// so no rule has a reason to fire until a test moves something.
#pragma once

#include <array>
#include <cstdint>

#include "engine/match_config.h"
#include "engine/referee/rule.h"
#include "engine/referee/rule_util.h"
#include "engine/tick_facts.h"
#include "engine/world_state.h"

namespace pitchlab::testing {

class Scene {
 public:
  explicit Scene(int half = 0) {
    world.half = half;
    world.game_state = GameState::kPlay;
    Park();
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Robots of each team on a line at y = 0.5 in their own half, x from 0.10 to 0.70
  // from the centre: outside every goal and penalty area.
  void Park() {
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        world.robots[t][r] = {};
        world.robots[t][r].pos = {OwnX(t, 0.10 + 0.15 * r), 0.5};
      }
    }
    SetBall({0.0, -0.4}, {-0.01, -0.4});
  }

  // World x of a point `distance` metres from the centre into `team`'s own half.
  double OwnX(int team, double distance) const {
    return OwnGoalSign(team, world.half) * distance;
  }
  // World position `depth` metres in front of `team`'s own goal line, at y = `y`.
  Vec2 FromOwnGoalLine(int team, double depth, double y) const {
    const int g = OwnGoalSign(team, world.half);
    return {g * (config.field.HalfLength() - depth), y};
  }
  // Same, measured from the goal line of the goal `team` attacks.
  Vec2 FromOpponentGoalLine(int team, double depth, double y) const {
    return FromOwnGoalLine(Opponent(team), depth, y);
  }

  void SetBall(Vec2 pos, Vec2 prev) {
    world.ball.pos = pos;
    world.ball.vel = {};
    ball_prev = prev;
  }
  // The ball stays where it is this tick (ball_prev = pos).
  void HoldBall() { ball_prev = world.ball.pos; }

  TickFacts Facts() const {
    TickFacts f;
    f.world = &world;
    f.field = &config.field;
    f.robot_size = config.robot.size;
    f.ball_radius = config.ball.radius;
    f.dt = config.Dt();
    f.ball_prev = ball_prev;
    f.ball_touch = ball_touch;
    f.goalkeeper_contacts = goalkeeper_contacts;
    return f;
  }

  MatchConfig config;
  WorldState world;
  Vec2 ball_prev;
  std::array<std::uint8_t, kTeams> ball_touch{0, 0};
  std::array<std::uint8_t, kTeams> goalkeeper_contacts{0, 0};
};

// Observes the same scripted tick up to `max_ticks` times; returns the 1-based tick on
// which `rule` first made a call, or 0 if it never did.
inline int FirstCallTick(Rule& rule, const Scene& scene, int max_ticks) {
  const TickFacts facts = scene.Facts();
  for (int tick = 1; tick <= max_ticks; ++tick) {
    if (rule.Observe(facts)) return tick;
  }
  return 0;
}

}  // namespace pitchlab::testing
