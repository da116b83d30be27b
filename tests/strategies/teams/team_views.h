// Helpers for the tests of the built-in teams beyond principle (strategies/teams/):
// a team of type T made through the registry, and deciding on a scripted view.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "strategies/core/registry.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab::test {

template <class T>
std::unique_ptr<T> MakeTeam(const std::string& spec) {
  std::unique_ptr<Strategy> s = MakeStrategy(spec);
  auto* t = dynamic_cast<T*>(s.get());
  if (t == nullptr) throw std::logic_error("MakeStrategy(" + spec + ") has another type");
  s.release();
  std::unique_ptr<T> out(t);
  out->Reset(1);
  return out;
}

// Decides `ticks` times on the same view (advancing the tick); the last command.
template <class T>
TeamCommand DecideTicks(T& s, TeamView v, int ticks = 1) {
  TeamCommand cmd;
  for (int k = 0; k < ticks; ++k) {
    cmd = s.Decide(v);
    ++v.tick;
    v.time += v.dt;
  }
  return cmd;
}

}  // namespace pitchlab::test
