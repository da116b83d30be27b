// Small teams for engine tests (the engine tests must not depend on strategies/).
#pragma once

#include <functional>
#include <string>

#include "base/rng.h"
#include "engine/match.h"
#include "engine/team.h"

namespace pitchlab::testing {

// Returns whatever a function of the view says.
class ScriptedTeam : public Team {
 public:
  using Fn = std::function<TeamCommand(const TeamView&)>;
  explicit ScriptedTeam(Fn fn = {}) : fn_(std::move(fn)) {}
  void Reset(std::uint64_t) override {}
  TeamCommand Decide(const TeamView& v) override { return fn_ ? fn_(v) : TeamCommand{}; }
  std::string Name() const override { return "scripted"; }

 private:
  Fn fn_;
};

// Drives every field robot at the ball (a crude pursuit) with a seeded random wobble,
// so different seeds give different matches.
class WobblyChaser : public Team {
 public:
  void Reset(std::uint64_t seed) override { rng_.Seed(seed); }
  TeamCommand Decide(const TeamView& v) override {
    TeamCommand c;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const BodyState& b = v.us[r];
      Vec2 target = r == 0 ? Vec2{-0.95 * v.field->HalfLength(), v.ball.pos.y * 0.5}
                           : v.ball.pos - Vec2{0.05, 0.0};
      const Vec2 d = target - b.pos;
      const double err = WrapAngle(std::atan2(d.y, d.x) - b.heading);
      const double fwd =
          std::cos(err) * std::min(1.0, d.Norm() * 4.0) * v.max_wheel_speed;
      const double turn = 0.6 * err * v.max_wheel_speed + 0.3 * (rng_.Uniform() - 0.5);
      c.wheels[r] = {fwd - turn, fwd + turn};
    }
    c.mode = 0;
    return c;
  }
  LabelSet Labels() const override { return {{"chase"}, {}}; }
  std::string Name() const override { return "wobbly_chaser"; }

 private:
  Rng rng_;
};

// Plays exactly like `inner` except on decision tick `tick`, where robot `robot`'s left
// wheel is driven at full speed against what `inner` asked for: a team one command away
// from `inner`, to show that the re-simulation checks catch a single changed input.
// Name and labels are `inner`'s, so a replay header cannot tell the two apart.
class PerturbedTeam : public Team {
 public:
  PerturbedTeam(Team& inner, std::int64_t tick, int robot)
      : inner_(inner), tick_(tick), robot_(robot) {}
  void Reset(std::uint64_t seed) override { inner_.Reset(seed); }
  TeamCommand Decide(const TeamView& v) override {
    TeamCommand c = inner_.Decide(v);
    if (v.tick == tick_) {
      double& left = c.wheels[robot_].left;
      left = left > 0.0 ? -v.max_wheel_speed : v.max_wheel_speed;  // (m/s)
    }
    return c;
  }
  LabelSet Labels() const override { return inner_.Labels(); }
  std::string Name() const override { return inner_.Name(); }

 private:
  Team& inner_;
  std::int64_t tick_;
  int robot_;
};

// A world with every robot parked along the side walls, out of the way, and the ball
// in a corner: a blank stage for scripted kinematics tests.
inline WorldState ParkedWorld(const MatchConfig& config) {
  WorldState w;
  const double hw = config.field.HalfWidth();
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      w.robots[t][r].pos = {-0.8 + 0.35 * r + 0.15 * t, (t == 0 ? -1 : 1) * (hw - 0.06)};
    }
  }
  w.ball.pos = {config.field.HalfLength() - 0.15, hw - 0.2};
  w.game_state = GameState::kPlay;
  w.restart_team = -1;
  return w;
}

}  // namespace pitchlab::testing
