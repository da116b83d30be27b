#include "experiments/run/scripted_start.h"

namespace pitchlab {

WorldState StartState(const ScriptedStart& start, const MatchConfig& config,
                      const WorldState& base) {
  WorldState s = base;
  s.half = start.half;
  // The second half's clock starts where the first half ends, so the match's half-time
  // whistle (at tick TicksPerHalf) falls inside a scripted start only on its last tick,
  // when it lasts the whole half: that game ends with the half_time (full_time) call.
  s.tick = start.half == 1 ? config.TicksPerHalf() : 0;
  s.time = static_cast<double>(s.tick) * config.Dt();
  s.score = {0, 0};
  s.ball = start.ball;
  for (int t = 0; t < kTeams; ++t) {
    if (start.robots[t]) s.robots[t] = *start.robots[t];
  }
  return s;
}

}  // namespace pitchlab
