// Scripted sequences of TickFacts for the tests of engine/match_stats.h
// (match_stats_*_test.cc): a Script drives a StatsRecorder tick by tick.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <utility>

#include "engine/match_stats.h"

namespace pitchlab::testing {

constexpr std::uint8_t Bit(int robot) { return static_cast<std::uint8_t>(1u << robot); }

// A scripted match: every robot parked 1 m from the centre (home at x = -1, away at
// x = +1), ball at the centre; a test moves what it needs and calls Tick().
class Script {
 public:
  explicit Script(StatsConfig config = {}, std::array<LabelSet, kTeams> labels = {},
                  double rolling_deceleration = 0.9)
      : recorder_(config, std::move(labels), rolling_deceleration) {
    world.game_state = GameState::kPlay;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      world.robots[kHome][r].pos = {-1.0, -0.6 + 0.3 * r};
      world.robots[kAway][r].pos = {1.0, -0.6 + 0.3 * r};
    }
  }

  void Park(int team, int robot) {
    world.robots[team][robot].pos = {team == kHome ? -1.0 : 1.0, -0.6 + 0.3 * robot};
  }
  void Tick(std::uint8_t home_touch = 0, std::uint8_t away_touch = 0,
            std::optional<Call> call = std::nullopt) {
    TickFacts facts;
    facts.world = &world;
    facts.field = &field;
    facts.ball_touch = {home_touch, away_touch};
    recorder_.Observe(facts, call, commands);
    ++world.tick;
  }
  // `n` untouched ticks in which the ball rolls on, slowing at `deceleration` (m/s^2)
  // as the engine's ball does, so its predicted stopping point stays put.
  void Roll(int n, double deceleration = 0.9) {
    for (int i = 0; i < n; ++i) {
      const double speed = world.ball.vel.Norm();
      if (speed > 0.0) {
        world.ball.vel *= std::max(0.0, speed - deceleration / 60.0) / speed;
      }
      world.ball.pos += world.ball.vel / 60.0;
      Tick();
    }
  }
  MatchStats Result() const { return recorder_.Result(); }

  FieldGeometry field = FieldPreset("mirosot");
  WorldState world;
  std::array<TeamCommand, kTeams> commands{};

 private:
  StatsRecorder recorder_;
};

inline Call MakeCall(CallKind kind, int team, FoulKind foul = FoulKind::kNone) {
  Call c;
  c.kind = kind;
  c.team = team;
  c.foul = foul;
  return c;
}

}  // namespace pitchlab::testing
