// The gains and tolerances of the shared control module (strategies/skills/), each
// with its unit and default. A strategy exposes all of them as parameters with one
// call and reads them back with another:
//
//   static const ParamTable table = ParamTable()
//       .Double(...)                       // the strategy's own parameters
//       .Include(SkillParamTable());       // + every SkillParams field below
//   ...
//   skills_ = ReadSkillParams(values);
//
// A strategy that wants other defaults passes them: SkillParamTable(my_defaults). A
// prefix ("keeper_") gives a second, independent set in the same table.
#pragma once

#include <string_view>

#include "strategies/core/params.h"

namespace pitchlab {

struct SkillParams {
  // Driving to a point or pose, turning.
  double max_speed = 2.0;            // cap on forward speed (m/s)
  double position_gain = 3.0;        // forward speed per metre left to go (1/s)
  double heading_gain = 12.0;        // turn rate per radian of heading error (1/s)
  double max_turn_rate = 25.0;       // cap on the commanded turn rate (rad/s)
  double turn_in_place_angle = 1.0;  // heading error above which it only turns (rad)
  double position_tolerance = 0.01;  // "arrived" within this distance (m)
  double heading_tolerance = 0.05;   // "facing" within this angle (rad)
  bool allow_reverse = true;         // drive backwards to a target behind (robots are
                                     //   symmetric, so either end may lead)
  double reverse_hysteresis = 0.2;   // extra heading error past 90 degrees before a
                                     //   moving robot changes its driving direction (rad)
  double pose_lead = 0.5;            // go-to-pose aims this fraction of the remaining
                                     //   distance behind the pose, to arrive aligned
  // Kicking: drive through the ball towards a target.
  double kick_behind_distance = 0.08;  // ball centre to the lining-up point (m); more
                                       //   than half a robot diagonal plus the ball
                                       //   radius, so turning there misses the ball
  double kick_align_distance = 0.02;   // off the ball-target line that still pushes (m)
  double kick_align_angle = 0.35;   // heading error (either end) that still pushes (rad)
  double kick_speed = 2.5;          // speed of the push (m/s)
  double kick_push_through = 0.15;  // the push aims this far past the ball (m)
  double kick_clearance = 0.10;     // sideways distance kept when going round the
                                    //   ball to get behind it (m)
  // Holding a line parallel to the goal line.
  double line_tolerance = 0.02;  // off the line before it drives back onto it (m)
  // Ball prediction and interception.
  double ball_deceleration = 0.9;  // rolling deceleration the prediction assumes (m/s^2)
  double intercept_horizon = 2.0;  // how far ahead interceptions are searched (s)
  double intercept_speed = 1.2;    // average robot speed the search assumes (m/s)
  // Keeping clear of robots.
  double avoid_radius = 0.15;  // centre distance kept from robots in the way, and at
                               //   which repulsion starts (m)
  double avoid_gain = 1.0;     // repulsion at contact, relative to the pull of the target
  // Wall guard.
  double wall_margin = 0.08;    // clearance to a wall at which slowing starts (m)
  double wall_min_speed = 0.3;  // speed factor kept at contact with a wall
};

// Every SkillParams field as a parameter (named `prefix` + field name), with
// `defaults` as the defaults. Numbers are tunable except ball_deceleration (a fact of
// the engine, not a choice).
ParamTable SkillParamTable(const SkillParams& defaults = {},
                           std::string_view prefix = "");

// The SkillParams held in `values` (as declared by SkillParamTable with `prefix`).
SkillParams ReadSkillParams(const ParamValues& values, std::string_view prefix = "");

}  // namespace pitchlab
