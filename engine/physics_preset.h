// Physics presets: the robots and the ball of one simulator, named, applied like field
// presets (the preset first, explicit robot.* and ball.* keys override it).
//
//   simurosot_2005  the defaults (engine/body_params.h): the figures identified for the
//                   2005-era SimuroSot simulator the paper played in.
//   firasim         FIRA's platform since 2020, FIRASim (ODE, a grSim derivative), as
//                   measured by stepping its own world classes with one robot or the ball
//                   alone (its default team configuration). Each value and the row it
//                   matches is in PhysicsPreset (physics_preset.cc) and in
//                   docs/physics.md; tests/experiments/scripted/fidelity/ checks every
//                   row.
//
// A preset sets robot.* and ball.* only: the field stays the league's (`field` is its
// own preset) and the decision rate, sub-steps and camera are match conditions of their
// own (docs/physics.md says which FIRASim uses).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/body_params.h"

namespace pitchlab {

struct PhysicsParams {
  RobotParams robot;
  BallParams ball;
};

inline constexpr const char* kDefaultPhysics = "simurosot_2005";

// The preset `name`; throws std::invalid_argument naming the allowed presets.
PhysicsParams PhysicsPreset(std::string_view name);
std::vector<std::string> PhysicsPresetNames();

}  // namespace pitchlab
