#include "engine/physics_response.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "engine/match.h"
#include "engine/team.h"

namespace pitchlab {
namespace {

// Home robot 1 is the subject; its wheels are held.
class HeldWheels : public Team {
 public:
  explicit HeldWheels(WheelCommand wheels) : wheels_(wheels) {}
  void Reset(std::uint64_t) override {}
  TeamCommand Decide(const TeamView&) override {
    TeamCommand c;
    c.wheels[1] = wheels_;
    return c;
  }
  std::string Name() const override { return "held_wheels"; }

 private:
  WheelCommand wheels_;
};

class Idle : public Team {
 public:
  void Reset(std::uint64_t) override {}
  TeamCommand Decide(const TeamView&) override { return {}; }
  std::string Name() const override { return "idle"; }
};

MatchConfig StageConfig(const MatchConfig& c) {
  MatchConfig s = c;
  s.field.length = 9.8;
  s.field.width = 9.8;
  s.referee.stalemate_time = 3600.0;  // no free balls while the ball is slow
  s.half_duration = 60.0;
  return s;
}

// One robot or the ball on the stage, everything else parked along the side walls.
struct Stage {
  MatchConfig config;
  HeldWheels home;
  Idle away;
  std::unique_ptr<Match> match;

  Stage(const MatchConfig& c, WheelCommand wheels, const BodyState& robot,
        const BallState& ball)
      : config(StageConfig(c)), home(wheels) {
    match = std::make_unique<Match>(config, home, away, 1);
    WorldState w;
    const double hw = config.field.HalfWidth();
    for (int t = 0; t < kTeams; ++t) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        w.robots[t][r].pos = {-2.0 + 0.5 * r + 0.25 * t, (t == 0 ? -1 : 1) * (hw - 0.3)};
      }
    }
    w.robots[0][1] = robot;
    w.ball = ball;
    w.game_state = GameState::kPlay;
    w.restart_team = -1;
    match->SetWorldState(w);
  }
  double Dt() const { return config.Dt(); }
  const BodyState& robot() const { return match->world().robots[0][1]; }
  const BallState& ball() const { return match->world().ball; }
};

// The first time `series` (one value per tick, tick 0 at t = 0) reaches `level`, linear
// between ticks; the series' end when it never does.
double TimeToReach(const std::vector<double>& series, double level, double dt) {
  for (std::size_t k = 1; k < series.size(); ++k) {
    if (series[k] >= level) {
      const double a = series[k - 1], b = series[k];
      const double f = b > a ? (level - a) / (b - a) : 1.0;
      return (static_cast<double>(k - 1) + std::clamp(f, 0.0, 1.0)) * dt;
    }
  }
  return static_cast<double>(series.size() - 1) * dt;
}

// The value of `series` at time `t`, linear between ticks.
double At(const std::vector<double>& series, double t, double dt) {
  const double k = t / dt;
  const std::size_t i = std::min(series.size() - 2, static_cast<std::size_t>(k));
  const double f = k - static_cast<double>(i);
  return series[i] + (series[i + 1] - series[i]) * f;
}

// Plays `seconds` (or until `done` says so) and returns f(stage) for tick 0 (the start)
// and every tick after it.
std::vector<double> Play(Stage& s, double seconds,
                         const std::function<double(const Stage&)>& f,
                         const std::function<bool(const Stage&)>& done = {}) {
  std::vector<double> out{f(s)};
  const int ticks = static_cast<int>(std::lround(seconds / s.Dt()));
  for (int k = 0; k < ticks && !(done && done(s)); ++k) {
    s.match->Step();
    out.push_back(f(s));
  }
  return out;
}

BodyState RobotAt(Vec2 pos, double heading, Vec2 vel = {}) {
  BodyState b;
  b.pos = pos;
  b.heading = heading;
  b.vel = vel;
  return b;
}

BallState BallAt(Vec2 pos, Vec2 vel = {}) { return {pos, vel}; }

// The ball parked out of the way for the robot-only responses.
BallState ParkedBall(const MatchConfig& c) {
  const MatchConfig s = StageConfig(c);
  return BallAt({s.field.HalfLength() - 0.3, s.field.HalfWidth() - 0.6});
}

}  // namespace

std::vector<PhysicsResponse> MeasurePhysicsResponses(const MatchConfig& config) {
  std::vector<PhysicsResponse> out;
  const double vmax = config.robot.max_wheel_speed;
  {
    // 4 s, or until 0.8 m before the far wall (a fast robot gets there first).
    Stage s(config, {vmax, vmax}, RobotAt({-4.5, 0.0}, 0.0), ParkedBall(config));
    const std::vector<double> v = Play(
        s, 4.0, [](const Stage& st) { return st.robot().vel.Norm(); },
        [](const Stage& st) { return st.robot().pos.x > 4.1; });
    out.push_back({"top_speed", v.back(), "m/s"});
    out.push_back({"time_to_63pct_speed", TimeToReach(v, 0.632 * v.back(), s.Dt()), "s"});
  }
  {
    Stage s(config, {-vmax, vmax}, RobotAt({0.0, 0.0}, 0.0), ParkedBall(config));
    const std::vector<double> w =
        Play(s, 2.0, [](const Stage& st) { return st.robot().angular_vel; });
    out.push_back({"top_turn_rate", w.back(), "rad/s"});
    out.push_back(
        {"time_to_63pct_turn_rate", TimeToReach(w, 0.632 * w.back(), s.Dt()), "s"});
  }
  {
    Stage s(config, {0.0, 0.0}, RobotAt({-2.0, -3.0}, 0.0),
            BallAt({-4.0, 2.0}, {1.5, 0.0}));
    const std::vector<double> v =
        Play(s, 1.3, [](const Stage& st) { return st.ball().vel.Norm(); });
    out.push_back(
        {"ball_deceleration", (At(v, 0.2, s.Dt()) - At(v, 1.2, s.Dt())) / 1.0, "m/s^2"});
  }
  for (const double speed : {2.9, 1.0}) {
    const double gap = 0.5 * config.robot.size + config.ball.radius + 0.1;
    Stage s(config, {speed, speed}, RobotAt({-4.0, 0.0}, 0.0, {speed, 0.0}),
            BallAt({-4.0 + gap, 0.0}));
    const std::vector<double> v =
        Play(s, 1.0, [](const Stage& st) { return st.ball().vel.Norm(); });
    out.push_back({speed == 2.9 ? "head_on_ratio_2.9" : "head_on_ratio_1.0",
                   *std::max_element(v.begin(), v.end()) / speed, ""});
  }
  {
    // Rolled from 0.3 m so that it meets the wall at 1.5 m/s.
    const MatchConfig stage = StageConfig(config);
    const double wall_y = stage.field.HalfWidth();
    const double start =
        std::sqrt(1.5 * 1.5 + 2.0 * config.ball.rolling_deceleration * 0.3);
    Stage s(config, {0.0, 0.0}, RobotAt({-2.0, -3.0}, 0.0),
            BallAt({0.0, wall_y - config.ball.radius - 0.3}, {0.0, start}));
    const std::vector<double> vy =
        Play(s, 1.5, [](const Stage& st) { return st.ball().vel.y; });
    std::size_t k = 1;
    while (k < vy.size() && vy[k] > 0.0) ++k;
    double kept = 0.0, later = 0.0;
    if (k < vy.size()) {
      const double before = vy[k - 1];
      kept = -vy[k] / before;
      const double t_after = static_cast<double>(k) * s.Dt() + 0.2;
      std::vector<double> speed(vy.size());
      for (std::size_t i = 0; i < vy.size(); ++i) speed[i] = std::abs(vy[i]);
      later = At(speed, t_after, s.Dt()) / before;
    }
    out.push_back({"wall_bounce_kept", kept, ""});
    out.push_back({"speed_kept_0.2s_after_bounce", later, ""});
  }
  return out;
}

}  // namespace pitchlab
