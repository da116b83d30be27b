// The responses a physics calibration is judged by (docs/physics.md): one robot or the
// ball alone on a scripted start, measured from the exact world state tick by tick:
//
//   top_speed                 robot from rest, both wheels at +max_wheel_speed for 4 s
//                             (or until it is 0.8 m from the far wall): its speed then
//                             (m/s)
//   time_to_63pct_speed       ...the time it first reaches 63.2% of that (s; linear
//                             between ticks)
//   top_turn_rate             robot from rest, wheels at -max / +max for 2 s: its turn
//                             rate at the end (rad/s)
//   time_to_63pct_turn_rate   ...the time it first reaches 63.2% of that (s)
//   ball_deceleration         ball rolled at 1.5 m/s: (speed at 0.2 s - speed at 1.2 s)
//                             / 1 s (m/s^2)
//   head_on_ratio_2.9, _1.0   robot driving at a steady 2.9 (1.0) m/s into a ball at
//                             rest, head on: the ball's top speed within 1 s / the
//                             robot's speed
//   wall_bounce_kept          ball rolled straight at a wall 0.3 m away, to meet it at
//                             1.5 m/s: its speed the tick after the bounce / the tick
//                             before
//   speed_kept_0.2s_after_bounce  ...its speed 0.2 s after that tick / the tick before
//
// The stage is the config's own (every robot.*, ball.* and top-level condition: decision
// rate, sub-steps) on a field enlarged to 9.8 m x 9.8 m, so a slow ramp has room, with
// no stalemate calls and every other robot parked out of the way.
#pragma once

#include <string>
#include <vector>

#include "engine/match_config.h"

namespace pitchlab {

struct PhysicsResponse {
  std::string name;  // as above
  double value = 0.0;
  std::string unit;  // "" when a ratio
};

// Every response above, in that order. Deterministic.
std::vector<PhysicsResponse> MeasurePhysicsResponses(const MatchConfig& config);

}  // namespace pitchlab
