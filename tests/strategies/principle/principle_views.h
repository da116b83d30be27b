// Scripted views and helpers for the `principle` tests (on top of test_views.h).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "strategies/core/registry.h"
#include "strategies/principle/principle.h"
#include "tests/strategies/test_views.h"

namespace pitchlab::test {

// A `principle` made through the registry from `spec`, as the engine would get it.
inline std::unique_ptr<Principle> MakePrinciple(const std::string& spec = "principle") {
  std::unique_ptr<Strategy> s = MakeStrategy(spec);
  auto* p = dynamic_cast<Principle*>(s.get());
  if (p == nullptr)
    throw std::logic_error("MakeStrategy(" + spec + ") is not a Principle");
  s.release();
  std::unique_ptr<Principle> out(p);
  out->Reset(1);
  return out;
}

// A view in play with the ball at rest at `ball`, our robots at `us` and theirs at
// `them`, everyone at rest; ours face +x, theirs -x.
inline TeamView ScriptedView(Vec2 ball, const std::array<Vec2, kRobotsPerTeam>& us,
                             const std::array<Vec2, kRobotsPerTeam>& them) {
  TeamView v = MakeView();
  v.half_duration = 300.0;
  v.ball.pos = ball;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    v.us[i] = BodyState{us[i], 0.0, {}, 0.0};
    v.them[i] = BodyState{them[i], kPi, {}, 0.0};
  }
  return v;
}

// Default opponents: spread over their half, away from the centre.
inline std::array<Vec2, kRobotsPerTeam> FarOpponents() {
  return {Vec2{1.0, 0.0}, Vec2{0.8, 0.6}, Vec2{0.8, -0.6}, Vec2{0.9, 0.3},
          Vec2{0.9, -0.3}};
}

// Decides `ticks` times on the same view (advancing the tick), returning the last
// command; the strategy's state is inspected afterwards.
inline TeamCommand DecideOn(Principle& s, TeamView v, int ticks = 1) {
  TeamCommand cmd;
  for (int k = 0; k < ticks; ++k) {
    cmd = s.Decide(v);
    ++v.tick;
    v.time += v.dt;
  }
  return cmd;
}

// Forward speed (m/s) of a wheel command.
inline double ForwardSpeed(const WheelCommand& w) { return 0.5 * (w.left + w.right); }

// Plays the strategy's commands forward on our robots with the unicycle model (the ball
// and the opponents stay where they are) for `ticks` decisions; returns the final view.
inline TeamView PlayForward(Principle& s, TeamView v, int ticks,
                            const Response& response = kEngineLike) {
  for (int k = 0; k < ticks; ++k) {
    const TeamCommand cmd = s.Decide(v);
    for (int r = 0; r < kRobotsPerTeam; ++r)
      StepUnicycle(v.us[r], cmd.wheels[r], v, response);
    ++v.tick;
    v.time += v.dt;
  }
  return v;
}

}  // namespace pitchlab::test
