// Scripted TeamViews for strategy and skill tests, and a small kinematic model to play
// a skill's commands forward without the engine.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/rng.h"
#include "engine/field_geometry.h"
#include "engine/team.h"

namespace pitchlab::test {

inline const FieldGeometry& TestField() {
  static const FieldGeometry field = FieldPreset("mirosot");
  return field;
}

// A view in play: ball at rest at the centre, our robots spread in our half facing +x,
// theirs mirrored in theirs, everything at rest.
inline TeamView MakeView() {
  TeamView v;
  v.field = &TestField();
  v.game_state = GameState::kPlay;
  const Vec2 spots[kRobotsPerTeam] = {
      {-1.0, 0.0}, {-0.6, 0.4}, {-0.6, -0.4}, {-0.3, 0.6}, {-0.3, -0.6}};
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    v.us[i].pos = spots[i];
    v.us[i].heading = 0.0;
    v.them[i].pos = -spots[i];
    v.them[i].heading = kPi;
  }
  return v;
}

// Moves every robot but `robot` (ours and theirs) out of the way, to the far corners,
// so a skill test sees no obstacles.
inline void ClearOthers(TeamView& v, int robot) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (i != robot) v.us[i].pos = {-0.9 + 0.1 * i, 0.8};
    v.them[i].pos = {0.5 + 0.1 * i, -0.8};
  }
}

inline void Place(TeamView& v, int robot, Vec2 pos, double heading) {
  v.us[robot] = BodyState{pos, heading, {}, 0.0};
}

// First-order response of the commanded speeds, as the engine's motors have (0: the
// robot follows its commands at once). The defaults of the engine's RobotParams are
// 17/60 s and 4/60 s.
struct Response {
  double linear_tau = 0.0;   // (s)
  double angular_tau = 0.0;  // (s)
};
inline constexpr Response kIdeal{};
inline constexpr Response kEngineLike{17.0 / 60.0, 4.0 / 60.0};

// One decision step of a unicycle (differential drive without slip): wheel speeds
// (clamped to the view's limit) give v = (l + r) / 2 and w = (r - l) / track, followed
// through `response`, then the pose is advanced by view.dt.
inline void StepUnicycle(BodyState& b, WheelCommand cmd, const TeamView& view,
                         const Response& response = kIdeal) {
  const double limit = view.max_wheel_speed;
  const double l = std::clamp(cmd.left, -limit, limit);
  const double r = std::clamp(cmd.right, -limit, limit);
  const double v_cmd = 0.5 * (l + r);
  const double w_cmd = (r - l) / view.wheel_track;
  const double dt = view.dt;
  auto follow = [dt](double current, double target, double tau) {
    return tau > 0.0 ? current + (target - current) * std::min(1.0, dt / tau) : target;
  };
  const double v =
      follow(b.vel.Dot(UnitFromAngle(b.heading)), v_cmd, response.linear_tau);
  const double w = follow(b.angular_vel, w_cmd, response.angular_tau);
  b.heading = WrapAngle(b.heading + w * dt);
  const Vec2 u = UnitFromAngle(b.heading);
  b.pos += u * (v * dt);
  b.vel = u * v;
  b.angular_vel = w;
}

// Plays `skill(view)` -> WheelCommand for robot `robot` for `steps` decisions, moving
// only that robot; `each(view)` is called after every step. Returns the robot's poses
// after each step.
template <typename Skill, typename Each>
std::vector<BodyState> RunSkill(TeamView& view, int robot, int steps, Skill&& skill,
                                const Response& response, Each&& each) {
  std::vector<BodyState> path;
  for (int k = 0; k < steps; ++k) {
    const WheelCommand cmd = skill(static_cast<const TeamView&>(view));
    StepUnicycle(view.us[robot], cmd, view, response);
    ++view.tick;
    view.time += view.dt;
    path.push_back(view.us[robot]);
    each(static_cast<const TeamView&>(view));
  }
  return path;
}
template <typename Skill>
std::vector<BodyState> RunSkill(TeamView& view, int robot, int steps, Skill&& skill,
                                const Response& response = kIdeal) {
  return RunSkill(view, robot, steps, skill, response, [](const TeamView&) {});
}

// A seeded sequence of synthetic views for conformance tests: bodies drift with
// random velocities and bounce inside the field; every few ticks something awkward
// happens (ball under a robot, in a corner, inside a goal, robots stacked, a new game
// state). Not physics, just varied and reproducible input.
inline std::vector<TeamView> SyntheticViews(std::uint64_t seed, int count,
                                            double max_wheel_speed = 2.9) {
  Rng rng(seed);
  TeamView v = MakeView();
  v.max_wheel_speed = max_wheel_speed;
  v.half_duration = 300.0;
  const double hx = TestField().HalfLength() - 0.04;
  const double hy = TestField().HalfWidth() - 0.04;
  auto random_point = [&] { return Vec2{rng.Uniform(-hx, hx), rng.Uniform(-hy, hy)}; };
  auto random_body = [&](BodyState& b) {
    b.pos = random_point();
    b.heading = rng.Uniform(-kPi, kPi);
    b.vel = UnitFromAngle(b.heading) * rng.Uniform(-1.5, 1.5);
    b.angular_vel = rng.Uniform(-10.0, 10.0);
  };
  for (auto& b : v.us) random_body(b);
  for (auto& b : v.them) random_body(b);
  v.ball.pos = random_point();
  v.ball.vel = {rng.Uniform(-2.0, 2.0), rng.Uniform(-2.0, 2.0)};

  auto drift = [&](Vec2& pos, Vec2& vel) {
    pos += vel * v.dt;
    if (std::abs(pos.x) > hx) {
      vel.x = -vel.x;
      pos.x = std::clamp(pos.x, -hx, hx);
    }
    if (std::abs(pos.y) > hy) {
      vel.y = -vel.y;
      pos.y = std::clamp(pos.y, -hy, hy);
    }
  };
  std::vector<TeamView> views;
  for (int k = 0; k < count; ++k) {
    v.tick = k;
    v.time = k * v.dt;
    for (auto* team : {&v.us, &v.them}) {
      for (auto& b : *team) {
        drift(b.pos, b.vel);
        b.heading = WrapAngle(b.heading + b.angular_vel * v.dt);
      }
    }
    drift(v.ball.pos, v.ball.vel);
    switch (rng.Below(40)) {
      case 0:
        v.ball.pos = v.us[rng.Below(kRobotsPerTeam)].pos;
        break;  // under a robot
      case 1:
        v.ball.pos = {hx, hy};
        v.ball.vel = {};
        break;  // in a corner
      case 2:
        v.ball.pos = {-TestField().HalfLength() - 0.05, 0.0};
        break;  // in our goal
      case 3:
        v.us[1].pos = v.us[2].pos;
        break;  // stacked robots
      case 4:
        v.us[0].pos = v.ball.pos;
        v.us[0].vel = {};
        break;
      case 5:
        v.game_state = static_cast<GameState>(rng.Below(6));
        break;
      case 6:
        v.ball.vel = {};
        break;
      default:
        break;
    }
    views.push_back(v);
  }
  return views;
}

}  // namespace pitchlab::test
