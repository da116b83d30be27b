#include "experiments/run/scripted_start.h"

#include <cmath>
#include <cstdint>

namespace pitchlab {

WorldState StartState(const ScriptedStart& start, const MatchConfig& config,
                      const WorldState& base) {
  WorldState s = base;
  s.half = start.half;
  // The second half's clock starts where the first half ends; a start late in a half
  // (clock near half_duration) plays through the half-time (full-time) whistle at tick
  // TicksPerHalf (2 TicksPerHalf).
  s.tick = (start.half == 1 ? config.TicksPerHalf() : 0) +
           static_cast<std::int64_t>(std::llround(start.clock / config.Dt()));
  s.time = static_cast<double>(s.tick) * config.Dt();
  s.score = {0, 0};
  s.ball = start.ball;
  for (int t = 0; t < kTeams; ++t) {
    if (start.robots[t]) s.robots[t] = *start.robots[t];
  }
  return s;
}

}  // namespace pitchlab
