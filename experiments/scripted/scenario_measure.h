// Measures of a scenario (`[[measure]]` tables of a scenario file): figures read from
// the played trajectory tick by tick -- how fast a robot gets to its top speed, how much
// of its speed a ball keeps at a wall -- so that a physics calibration is checked on a
// scripted situation (docs/physics.md; experiments/scenarios/physics/). One table:
//
//   [[measure]]
//   name = "time_to_63pct_speed"  # the output's label (letters, digits, _ . -)
//   of = "home 1 speed"           # SUBJECT SIGNAL: "ball" or "home N" / "away N"
//                                 #   (N = 0..4), and speed (m/s), vx, vy (m/s, world
//                                 #   frame) or turn_rate (rad/s, counter-clockwise)
//   stat = "time_to_fraction"     # what is read from the signal (below)
//   fraction = 0.632              # the keys of the stat
//   t = 3.0
//   per = 2.9                     # optional: the figure divided by this (a ratio)
//
// The signal is a series: its value at the scenario's start (t = 0, from the file's
// poses and velocities) and after every tick (t = tick / decision_hz); "at time t" is
// linear between ticks. The stats:
//
//   at                   its value at time `t` (s)
//   max                  its largest value over the scenario
//   time_to_fraction     the first time it reaches `fraction` x its value at time `t`,
//                        linear between ticks (s); the scenario's end when it never does
//   deceleration         (value at `from` - value at `to`) / (to - from) (unit/s)
//   kept_at_reversal     |value| on the first tick after it changes sign / |value| on
//                        the tick before (a bounce's kept fraction); 0 when it never does
//   kept_after_reversal  |value| `after` s after that tick / |value| on the tick before
//
// Times must lie within the scenario's `seconds`. Deterministic.
#pragma once

#include <string>
#include <vector>

#include "engine/replay.h"

namespace pitchlab {

enum class MeasureSignal { kSpeed, kVx, kVy, kTurnRate };
enum class MeasureStat {
  kAt,
  kMax,
  kTimeToFraction,
  kDeceleration,
  kKeptAtReversal,
  kKeptAfterReversal
};

struct ScenarioMeasure {
  std::string name;
  std::string of;  // as written, for messages and output
  int team = -1;   // -1: the ball
  int robot = 0;
  MeasureSignal signal = MeasureSignal::kSpeed;
  MeasureStat stat = MeasureStat::kAt;
  double t = 0.0, fraction = 0.0, from = 0.0, to = 0.0, after = 0.0;  // (s), fraction
  double per = 0.0;                                                   // 0: not a ratio
};

struct MeasuredFigure {
  std::string name;
  double value = 0.0;
  std::string unit;  // "m/s", "rad/s", "s", "m/s^2", "rad/s^2"; "" for a ratio
};

// The names of the signals and stats as the file spells them, in the enums' order.
const std::vector<std::string>& MeasureSignalNames();
const std::vector<std::string>& MeasureStatNames();

// The signal of `m` over `replay`: its start state (`start`, the scenario's tick 0:
// ball and robot velocities as given, turn rates 0) and every recorded tick.
std::vector<double> MeasureSeries(const ScenarioMeasure& m, const TickRecord& start,
                                  const Replay& replay);
// Every measure over the played scenario, in order; `dt` is one tick (s).
std::vector<MeasuredFigure> MeasureScenario(const std::vector<ScenarioMeasure>& measures,
                                            const TickRecord& start, const Replay& replay,
                                            double dt);

}  // namespace pitchlab
