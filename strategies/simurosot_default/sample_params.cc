#include "strategies/simurosot_default/sample_params.h"

#include <array>

namespace pitchlab::sample_team {

namespace {

// One declaration per double field: the table and the reader share it, so a field
// cannot be declared under one name and read under another.
struct DoubleField {
  const char* name;
  double SampleParams::*member;
  double min, max;
  const char* unit;
  const char* help;
};

constexpr std::array kDoubleFields = {
    DoubleField{"goto_speed", &SampleParams::goto_speed, 0, 125, "units",
                "Position(): cruising speed vc"},
    DoubleField{"goto_ramp_rate", &SampleParams::goto_ramp_rate, 0.01, 100, "1/in",
                "Position(): steepness of the speed ramp 1/(1+exp(-rate*d))"},
    DoubleField{"goto_ramp_offset", &SampleParams::goto_ramp_offset, 0, 1, "",
                "Position(): subtracted from the speed ramp"},
    DoubleField{"goto_band1", &SampleParams::goto_band1, 0, 200, "in",
                "Position(): beyond this distance the turn gain is goto_gain1"},
    DoubleField{"goto_band2", &SampleParams::goto_band2, 0, 200, "in",
                "Position(): beyond this distance the turn gain is goto_gain2"},
    DoubleField{"goto_band3", &SampleParams::goto_band3, 0, 200, "in",
                "Position(): beyond this distance the turn gain is goto_gain3"},
    DoubleField{"goto_band4", &SampleParams::goto_band4, 0, 200, "in",
                "Position(): beyond this distance goto_gain4, nearer goto_gain5"},
    DoubleField{"goto_gain1", &SampleParams::goto_gain1, 0, 2, "units/deg",
                "Position(): turn gain far away"},
    DoubleField{"goto_gain2", &SampleParams::goto_gain2, 0, 2, "units/deg",
                "Position(): turn gain, second band"},
    DoubleField{"goto_gain3", &SampleParams::goto_gain3, 0, 2, "units/deg",
                "Position(): turn gain, third band"},
    DoubleField{"goto_gain4", &SampleParams::goto_gain4, 0, 2, "units/deg",
                "Position(): turn gain, fourth band"},
    DoubleField{"goto_gain5", &SampleParams::goto_gain5, 0, 2, "units/deg",
                "Position(): turn gain close to the target"},
    DoubleField{"goto_reverse_angle", &SampleParams::goto_reverse_angle, 90, 180, "deg",
                "Position(): target further behind than this: drive backwards"},
    DoubleField{"goto_forward_angle", &SampleParams::goto_forward_angle, 0, 90, "deg",
                "Position(): target within this ahead: drive forwards (else spin)"},
    DoubleField{"goto_reverse_max_error", &SampleParams::goto_reverse_max_error, 0, 180,
                "deg", "Position(): heading error cap while reversing"},
    DoubleField{"goto_near_distance", &SampleParams::goto_near_distance, 0, 50, "in",
                "Position(): nearer than this and facing within goto_near_angle ..."},
    DoubleField{"goto_near_angle", &SampleParams::goto_near_angle, 0, 90, "deg",
                "Position(): ... the turn gain drops to goto_near_gain"},
    DoubleField{"goto_near_gain", &SampleParams::goto_near_gain, 0, 2, "units/deg",
                "Position(): turn gain when nearly there"},
    DoubleField{"goto_spin_gain", &SampleParams::goto_spin_gain, 0, 2, "units/deg",
                "Position(): turn-in-place gain for a target to the side"},
    DoubleField{"turn_wide_angle", &SampleParams::turn_wide_angle, 0, 90, "deg",
                "Angle(): error above which turn_wide_gain applies"},
    DoubleField{"turn_wide_gain", &SampleParams::turn_wide_gain, 0, 2, "units/deg",
                "Angle(): turn gain for a large error"},
    DoubleField{"turn_narrow_angle", &SampleParams::turn_narrow_angle, 0, 90, "deg",
                "Angle(): error above which turn_narrow_gain applies; below, stop"},
    DoubleField{"turn_narrow_gain", &SampleParams::turn_narrow_gain, 0, 2, "units/deg",
                "Angle(): turn gain for a moderate error"},
    DoubleField{"shuttle_speed", &SampleParams::shuttle_speed, 0, 125, "units",
                "Goalie1/Defend: bang-bang shuttle speed"},
    DoubleField{"shuttle_deadband", &SampleParams::shuttle_deadband, 0, 20, "in",
                "Goalie1/Defend: distance in y from the ball that counts as level"},
    DoubleField{"shuttle_heading_tolerance", &SampleParams::shuttle_heading_tolerance, 0,
                45, "deg", "Goalie1/Defend: heading error left uncorrected"},
    DoubleField{"shuttle_heading_gain", &SampleParams::shuttle_heading_gain, 0, 10,
                "units/deg",
                "Goalie1/Defend: wheel correction per degree of heading error"},
    DoubleField{"keeper_low", &SampleParams::keeper_low, 0, 72, "in",
                "Goalie1: band start, inches below the field's top bound"},
    DoubleField{"keeper_high", &SampleParams::keeper_high, 0, 72, "in",
                "Goalie1: band end, inches below the field's top bound"},
    DoubleField{"defender1_low", &SampleParams::defender1_low, 0, 72, "in",
                "robot 1's Defend band start, inches below the top bound (pitchlab)"},
    DoubleField{"defender1_high", &SampleParams::defender1_high, 0, 72, "in",
                "robot 1's Defend band end, inches below the top bound (pitchlab)"},
    DoubleField{"defender2_low", &SampleParams::defender2_low, 0, 72, "in",
                "robot 2's Defend band start, inches below the top bound (pitchlab)"},
    DoubleField{"defender2_high", &SampleParams::defender2_high, 0, 72, "in",
                "robot 2's Defend band end, inches below the top bound (pitchlab)"},
    DoubleField{"attack_speed", &SampleParams::attack_speed, 0, 125, "units",
                "Attack2: speed when facing the aim point"},
    DoubleField{"attack_steer", &SampleParams::attack_steer, 0, 125, "units",
                "Attack2: steering difference between the wheels while driving"},
    DoubleField{"attack_drive_angle", &SampleParams::attack_drive_angle, 0, 180, "deg",
                "Attack2: heading error below which it drives (else pivots)"},
    DoubleField{"attack_aim_offset", &SampleParams::attack_aim_offset, 0, 30, "in",
                "Attack2: aim this far behind the ball"},
    DoubleField{"attack_level_band", &SampleParams::attack_level_band, 0, 30, "in",
                "Attack2: level with the ball within this and behind it: aim at it"},
    DoubleField{"attack_margin_y", &SampleParams::attack_margin_y, 0, 30, "in",
                "Attack2: aim point kept this far off the top and bottom bounds"},
    DoubleField{"attack_margin_x", &SampleParams::attack_margin_x, 0, 30, "in",
                "Attack2: aim point kept this far off the left and right bounds"},
    DoubleField{"guard_margin_y", &SampleParams::guard_margin_y, 0, 40, "in",
                "NearBound2: distance from the top/bottom bound where it slows"},
    DoubleField{"guard_heading_min", &SampleParams::guard_heading_min, 0, 180, "deg",
                "NearBound2: heading towards that wall from ..."},
    DoubleField{"guard_heading_max", &SampleParams::guard_heading_max, 0, 180, "deg",
                "NearBound2: ... to this"},
    DoubleField{"guard_divisor_y", &SampleParams::guard_divisor_y, 1, 100, "",
                "NearBound2: forward wheel speeds divided by this there"},
    DoubleField{"guard_margin_x", &SampleParams::guard_margin_x, 0, 40, "in",
                "NearBound2: distance from the left/right bound where it slows"},
    DoubleField{"guard_divisor_x", &SampleParams::guard_divisor_x, 1, 100, "",
                "NearBound2: forward wheel speeds divided by this there"},
    DoubleField{"keeper_line", &SampleParams::keeper_line, -3, 30, "in",
                "goalkeeper's line, in front of the goal line (pitchlab)"},
    DoubleField{"defender_line", &SampleParams::defender_line, 0, 80, "in",
                "defenders' line, in front of the goal line (pitchlab)"},
    DoubleField{"keeper_return_distance", &SampleParams::keeper_return_distance, 0.5, 80,
                "in", "goalkeeper off its line by more: Position() back (pitchlab)"},
    DoubleField{"defender_return_distance", &SampleParams::defender_return_distance, 0.5,
                80, "in", "defender off its line by more: Position() back (pitchlab)"},
    DoubleField{"align_angle", &SampleParams::align_angle, 0, 90, "deg",
                "on its line but turned more than this: Angle() first (pitchlab)"},
    DoubleField{"goal_area_depth", &SampleParams::goal_area_depth, 0, 40, "in",
                "own goal area's depth from the goal line (pitchlab, 0.15 m)"},
    DoubleField{"goal_area_width", &SampleParams::goal_area_width, 0, 70, "in",
                "own goal area's width along the goal line (pitchlab, 0.50 m)"},
    DoubleField{"attack_area_clearance", &SampleParams::attack_area_clearance, 0, 40,
                "in",
                "Attack2 keeps its aim this far out of the own goal area: its stopping "
                "distance (pitchlab)"},
};

}  // namespace

const ParamTable& SampleParamTable() {
  static const ParamTable table = [] {
    const SampleParams defaults;
    ParamTable t;
    for (const DoubleField& f : kDoubleFields) {
      t.Double(f.name, defaults.*(f.member), f.min, f.max, f.unit, f.help).Fixed();
    }
    t.Bool("shuttle_either_end", defaults.shuttle_either_end,
           "Goalie1/Defend face -y or +y, whichever is nearer (the sample: always -y)");
    t.Bool("attack_predicts", defaults.attack_predicts,
           "Attack2 aims at PredictBall's one-step prediction instead of the ball");
    t.Bool("restart_kicker", defaults.restart_kicker,
           "robot 1 (placed at the ball) plays Attack2 at our restarts and free "
           "balls, the goalkeeper at our goal kicks");
    t.Bool("keeper_meets_penalty", defaults.keeper_meets_penalty,
           "at the opponents' penalty kick the goalkeeper goes at the ball (the "
           "sample's PENALTY_KICK case)");
    t.Bool("avoid_own_goal_area", defaults.avoid_own_goal_area,
           "Attack2 never aims into the own goal area (pitchlab; the sample does)");
    return t;
  }();
  return table;
}

SampleParams ReadSampleParams(const ParamValues& values) {
  SampleParams p;
  for (const DoubleField& f : kDoubleFields) p.*(f.member) = values.GetDouble(f.name);
  p.shuttle_either_end = values.GetBool("shuttle_either_end");
  p.attack_predicts = values.GetBool("attack_predicts");
  p.restart_kicker = values.GetBool("restart_kicker");
  p.keeper_meets_penalty = values.GetBool("keeper_meets_penalty");
  p.avoid_own_goal_area = values.GetBool("avoid_own_goal_area");
  return p;
}

}  // namespace pitchlab::sample_team
