// The constants of the SimuroSot sample team (`simurosot_default`), one field per
// constant, in the sample's own units: inches, degrees, and wheel units (-125 ... 125,
// 125 = top speed). Defaults are the values of the simulator's sample Strategy.cpp
// (SimuroSot v1.5a: Position, Angle, Goalie1, Defend, Attack2, NearBound2; read in the
// public copies of that file that FIRA teams keep in their repositories), except the
// fields marked "pitchlab", which are our own choices for what the sample left to the
// simulator (where the defenders stand, bringing a displaced robot back).
//
// Frame: the sample was written for the team that defends the RIGHT goal (x = 93.4 in)
// and attacks towards -x; "Ay" is a distance below the field's top bound
// (fieldBounds.top - y, inches), as the sample measures its shuttle bands.
#pragma once

#include "strategies/core/params.h"

namespace pitchlab::sample_team {

struct SampleParams {
  // Position(robot, x, y): go to a point (from the textbook controller the sample cites,
  // "robot soccer system p329"). Forward speed goto_speed * (1 / (1 + exp(-rate * d))
  // - offset); turn gain (units per degree of heading error) by distance bands.
  double goto_speed = 70.0;         // vc (units)
  double goto_ramp_rate = 3.0;      // steepness of the speed ramp in distance (1/in)
  double goto_ramp_offset = 0.3;    // subtracted from the ramp
  double goto_band1 = 100.0;        // beyond this distance: turn gain goto_gain1 (in)
  double goto_band2 = 50.0;         //   ... goto_gain2 (in)
  double goto_band3 = 30.0;         //   ... goto_gain3 (in)
  double goto_band4 = 20.0;         //   ... goto_gain4; nearer: goto_gain5 (in)
  double goto_gain1 = 17.0 / 90.0;  // (units/deg)
  double goto_gain2 = 19.0 / 90.0;
  double goto_gain3 = 21.0 / 90.0;
  double goto_gain4 = 23.0 / 90.0;
  double goto_gain5 = 25.0 / 90.0;
  double goto_reverse_angle =
      95.0;  // target more than this behind: drive backwards (deg)
  double goto_forward_angle = 85.0;      // within this ahead: drive forwards; between the
                                         //   two: turn in place (deg)
  double goto_reverse_max_error = 80.0;  // heading error cap when reversing (deg)
  double goto_near_distance = 5.0;       // close to the target ... (in)
  double goto_near_angle = 40.0;         // ... and facing it within this (deg) ...
  double goto_near_gain = 0.1;           // ... the turn gain drops to this (units/deg)
  double goto_spin_gain = 0.17;  // turn-in-place gain between the two angles (units/deg)
  // Angle(robot, angle): turn in place to a heading, either end.
  double turn_wide_angle = 50.0;       // error above which turn_wide_gain applies (deg)
  double turn_wide_gain = 9.0 / 90.0;  // (units/deg)
  double turn_narrow_angle = 20.0;     // error above which turn_narrow_gain applies;
                                       //   below, it stops (deg)
  double turn_narrow_gain = 11.0 / 90.0;  // (units/deg)
  // Goalie1 / Defend: shuttle along a line parallel to the goal line, facing down the
  // field's width, towards the ball's y, limited to a band of Ay.
  double shuttle_speed = 100.0;            // bang-bang drive (units)
  double shuttle_deadband = 0.9;           // |y - ball y| that counts as level (in)
  double shuttle_heading_tolerance = 0.5;  // heading error left uncorrected (deg)
  double shuttle_heading_gain = 1.0;       // units added to one wheel per degree
  double keeper_low = 27.0;  // goalkeeper's band: Ay in [low, high] = the goal mouth (in)
  double keeper_high = 43.0;
  double defender1_low = 10.0;  // pitchlab: robot 1's band (Ay, in), the upper side
  double defender1_high = 38.0;
  double defender2_low = 32.0;  // pitchlab: robot 2's band (Ay, in), the lower side
  double defender2_high = 60.0;
  // Attack2: chase the ball, aiming behind it, and push it towards the opponents' goal.
  double attack_speed = 100.0;       // forward speed when facing the aim point (units)
  double attack_steer = 10.0;        // one wheel slower by this to steer (units)
  double attack_drive_angle = 40.0;  // heading error below which it drives (deg)
  double attack_aim_offset = 5.0;    // aim this far behind the ball along x (in) ...
  double attack_level_band = 7.0;    // ... unless level with it within this in y and
                                     //   already behind it (in)
  double attack_margin_y = 2.5;      // aim point kept this far off the top/bottom (in)
  double attack_margin_x = 3.0;      // ... and off the left/right bounds (in)
  // NearBound2: the wall guard (forward wheel speeds divided near walls).
  double guard_margin_y = 15.0;     // within this of the top/bottom bound ... (in)
  double guard_heading_min = 45.0;  // ... heading towards it, between these ... (deg)
  double guard_heading_max = 130.0;
  double guard_divisor_y = 3.0;  // ... positive wheel speeds divided by this
  double guard_margin_x = 10.0;  // within this of the left/right bound (in) ...
  double guard_divisor_x = 2.0;  // ... positive wheel speeds divided by this
  // pitchlab: lines and coming back to them (the sample only shuttles along y, so a
  // pushed robot would stay off its line).
  double keeper_line = 3.0;     // goalkeeper's line: inches in front of the goal line
  double defender_line = 18.0;  // defenders' line: inches in front of the goal line
  double keeper_return_distance = 2.0;    // off its line by more: Position() back (in)
  double defender_return_distance = 4.0;  // the same for the defenders (in)
  double align_angle = 45.0;       // on its line but turned further than this from the
                                   //   shuttle direction: Angle() first (deg)
  bool shuttle_either_end = true;  // shuttle facing -y or +y, whichever is nearer (the
                                   //   sample always turns to face -y)
  bool attack_predicts =
      false;                   // Attack2 aims at PredictBall's ball, not the current one
  bool restart_kicker = true;  // robot 1 plays Attack2 at our restarts and free balls,
                               //   the goalkeeper at our goal kicks
  // The sample's own restart case: at the opponents' penalty kick (PENALTY_KICK with
  // whosBall the other colour) the goalkeeper goes at the ball, MoonAttack(home[0]) =
  // Position() to predictedBall. Measured (strategies/simurosot_default/FIDELITY.md):
  // principle converts 56% of its penalties instead of 94%.
  bool keeper_meets_penalty = true;
  // pitchlab: the league rule the sample ignores (more than one defender in the own goal
  // area is a penalty): Attack2 never aims into the own goal area grown by
  // attack_area_clearance; it waits at its edge instead.
  bool avoid_own_goal_area = true;
  double goal_area_depth = 5.9055;  // 0.15 m from the goal line (in)
  double goal_area_width = 19.685;  // 0.50 m along the goal line (in)
  // The chaser's stopping distance, so the guard holds under pitchlab's robot dynamics:
  // at attack_speed 100 units (2.32 m/s) with the calibrated linear_tau (0.283 s,
  // engine/referee/RULES.md) a chaser that Position() turns back at the edge runs on
  // about 0.46 m = 18 in. The old 4 in (a robot's half size and a margin) let it
  // overshoot into the goal area beside its goalkeeper: 6 penalties a game given away
  // (FIDELITY.md).
  double attack_area_clearance = 18.0;  // (in)
};

// Every field above as a Fixed() parameter, with its unit and meaning.
const ParamTable& SampleParamTable();
SampleParams ReadSampleParams(const ParamValues& values);

}  // namespace pitchlab::sample_team
