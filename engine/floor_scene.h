// The Box2D-only floor: what a headless 5-vs-5 SimuroSot match costs when Box2D does
// all the work. The speed goals are ratios to it (`pitchlab bench`, tests/benchmarks).
//
// It is the scene of the reference benchmark the project's speed targets were set
// against (a Box2D 2.4.1 floor kept outside this repository), rebuilt here so that CI
// can measure it in the same run as the engine: the same field (one clockwise chain
// loop, 2.2 m x 1.8 m, 0.4 m goal mouths 0.15 m deep, 7 cm corner triangles), ten
// 7.5 cm square robots of 0.5 kg driven to simple go-to-ball targets by impulses
// (forward traction 5 m/s^2 for team A and 3 m/s^2 for team B, top wheel speeds 2.0 and
// 1.6 m/s, lateral grip 0.8 g, yaw servo), a 0.046 kg golf ball (restitution 0.6,
// linear damping 0.5), zero gravity, kick-off after a goal or 5 s of still ball. It
// steps in metres at 60 Hz with 8 velocity and 3 position iterations, continuous
// collision on, and stock Box2D's step profiling (its wall-clock timer) on, as the
// reference pays it. The arithmetic is single precision in the reference's order, so
// seed 1 ends with the reference's hash (373d6c5cb09fedf1 on this toolchain), which is
// how the two are known to be the same scene.
#pragma once

#include <cstdint>

namespace pitchlab {

struct FloorResult {
  std::uint64_t hash = 0;  // FNV-1a over the float bits of every body's end state + score
  std::int64_t steps = 0;
  int goals_a = 0, goals_b = 0, free_balls = 0;
};

// Plays one floor match of `seconds` (simulated) with kick-off jitter from `seed`.
// Turns Box2D's step profiling on for its duration (engine/box2d_profiling.h), so no
// other world may be stepping on another thread meanwhile.
FloorResult RunFloorMatch(double seconds, std::uint64_t seed);

}  // namespace pitchlab
