#include "strategies/principle/principle_params.h"

#include <variant>

namespace pitchlab {
namespace {

// One row per PrincipleParams field: the single list that both declares the table and
// reads it back, so the two cannot drift apart. Defaults come from PrincipleParams{}.
struct Row {
  const char* name;
  std::variant<double PrincipleParams::*, bool PrincipleParams::*> member;
  double min, max;
  const char* unit;
  const char* help;
};

// Calibration notes (defaults not fixed by the paper). Measured with `pitchlab match
// --home 'principle(...)' --away simurosot_default --games 100 --minutes 5 --seed 11`
// (the sd of the goal difference is about 2.8, so its standard error is about 0.3):
//  - possession_distance 0.09 m: contact is at half a robot plus the ball radius
//    (0.059 m) face on and 0.074 m at a corner; 0.09 m counts a ball just pushed off
//    the robot's face as still held, the paper's "within shooting distance". 0.12,
//    0.15 and 0.2 m played alike (goal difference 5.7 to 6.6).
//  - area_margin 0.09 m: field robots kept this far from their goal area are rarely
//    pushed into it by opponents; goal-area penalties per game fell from 1.55 (0.03 m)
//    to 1.05 (0.06 m), 0.7 (0.09 m) and 0.7 (0.12 m, which cost goals).
//  - keeper_keep_off 0.11 m (about a robot's diagonal plus a little): goalkeeper
//    charges per game fell from 4.5 (off) to 1.6, with the back-off at full speed.
//  - defender_clear_cone 1.0 rad: 0.6 rad conceded more (goal difference 5.5 against
//    6.3 and 6.25 at 1.0 and 1.3 rad); shot_margin 0.05 m: 0.1 m scored less.
//  - keeper_line / keeper_reach keep the keeper's square over the goal mouth (0.40 m)
//    without leaving its goal area (0.15 m deep).
//  - the defense lines of the attack tactic stay outside the penalty area (0.35 m) so
//    that the penalty-area count is left to the goalkeeper and the ball-goer.
//  - k1 = 0.75 is the paper's; 0.5 and 1.0 played alike here (5.5 and 6.0 against 5.7).
//  - With these defaults (500 games, seed 1): goal difference 6.27 (95% interval 6.03 to
//    6.51), 1.9 fouls and 0.45 own goals per game, 36% of the time in the defense tactic.
const Row kRows[] = {
    {"k1", &PrincipleParams::k1, 0.0, 1.0, "",
     "fitness weight of the ball distance; the goal distance gets k2 = 1 - k1"},
    {"halfway_x", &PrincipleParams::halfway_x, -0.5, 0.5, "m",
     "x of the line between the defense (ball behind) and attack tactics"},
    {"tactic_hysteresis", &PrincipleParams::tactic_hysteresis, 0.0, 0.3, "m",
     "the ball must pass the tactic line by this much to change tactic"},
    {"possession_distance", &PrincipleParams::possession_distance, 0.04, 0.3, "m",
     "ball centre to robot centre within which the robot has the ball"},
    {"swap_margin", &PrincipleParams::swap_margin, 0.0, 0.5, "m",
     "E8: the supporter takes over when nearer to the ball than the attacker by this"},
    {"shot_margin", &PrincipleParams::shot_margin, 0.0, 0.18, "m",
     "a shot counts as on target when it passes at least this far inside a post"},
    {"keeper_line", &PrincipleParams::keeper_line, 0.0, 0.15, "m",
     "goalkeeper's tracking line: distance of its centre from the goal line"},
    {"keeper_reach", &PrincipleParams::keeper_reach, 0.0, 0.25, "m",
     "farthest the goalkeeper goes from the goal's centre line (the goal mouth)"},
    {"keeper_zone_depth", &PrincipleParams::keeper_zone_depth, 0.05, 0.35, "m",
     "goalkeeper zone: depth from the goal line"},
    {"keeper_zone_half_width", &PrincipleParams::keeper_zone_half_width, 0.1, 0.4, "m",
     "goalkeeper zone: extent either side of the goal's centre line"},
    {"keeper_clear_margin", &PrincipleParams::keeper_clear_margin, 0.0, 0.2, "m",
     "the goalkeeper clears a ball within its goal area grown by this (at least by "
     "area_margin)"},
    {"keeper_clear_angle", &PrincipleParams::keeper_clear_angle, 0.0, 1.4, "rad",
     "goalkeeper's clearing kick: angle from +x towards the ball's side, and the widest "
     "it takes as lined up"},
    {"defender_pass", &PrincipleParams::defender_pass, 0, 1, "",
     "defense: the active defender shoots to the waiting forward nearer the ball "
     "(else at the opponents' goal)"},
    {"defender_clear_cone", &PrincipleParams::defender_clear_cone, 0.0, 1.5, "rad",
     "defense: the active defender, lined up within this angle of +x, clears at once"},
    {"passive_standoff", &PrincipleParams::passive_standoff, 0.08, 0.5, "m",
     "passive defender: distance from its opponent, towards the ball"},
    {"passive_switch_margin", &PrincipleParams::passive_switch_margin, 0.0, 0.5, "m",
     "passive defender: another opponent must be nearer by this to be marked instead"},
    {"attacker_wait_x", &PrincipleParams::attacker_wait_x, 0.0, 1.0, "m",
     "defense: x of the attacker's waiting spot in the opponent half"},
    {"attacker_wait_y", &PrincipleParams::attacker_wait_y, -0.8, 0.8, "m",
     "defense: y of the attacker's waiting spot"},
    {"supporter_wait_x", &PrincipleParams::supporter_wait_x, 0.0, 1.0, "m",
     "defense: x of the supporter's waiting spot in the opponent half"},
    {"supporter_wait_y", &PrincipleParams::supporter_wait_y, -0.8, 0.8, "m",
     "defense: y of the supporter's waiting spot"},
    {"active_defense_line", &PrincipleParams::active_defense_line, 0.35, 1.1, "m",
     "attack: active defender's line, distance from the own goal line"},
    {"active_defense_reach", &PrincipleParams::active_defense_reach, 0.1, 0.85, "m",
     "attack: farthest the active defender goes from the centre line (|y|)"},
    {"passive_defense_line", &PrincipleParams::passive_defense_line, 0.15, 1.1, "m",
     "attack: passive defender's line, distance from the own goal line"},
    {"passive_defense_reach", &PrincipleParams::passive_defense_reach, 0.1, 0.85, "m",
     "attack: farthest the passive defender goes from the centre line (|y|)"},
    {"supporter_line_y", &PrincipleParams::supporter_line_y, 0.0, 0.85, "m",
     "attack: |y| of the supporter's line parallel to the touchline, away from the ball"},
    {"supporter_side_hysteresis", &PrincipleParams::supporter_side_hysteresis, 0.0, 0.5,
     "m",
     "attack: the ball must cross the centre line by this to move the supporter over"},
    {"supporter_x_offset", &PrincipleParams::supporter_x_offset, -0.5, 0.8, "m",
     "attack: the supporter follows the ball this far behind it along x"},
    {"supporter_min_x", &PrincipleParams::supporter_min_x, -0.5, 1.0, "m",
     "attack: supporter zone, smallest x"},
    {"supporter_max_x", &PrincipleParams::supporter_max_x, 0.0, 1.05, "m",
     "attack: supporter zone, largest x"},
    {"area_margin", &PrincipleParams::area_margin, 0.0, 0.15, "m",
     "clearance kept outside an area a robot may not enter"},
    {"area_lookahead", &PrincipleParams::area_lookahead, 0.0, 1.0, "s",
     "a field robot heading into its own goal area within this time is turned out"},
    {"keeper_keep_off", &PrincipleParams::keeper_keep_off, 0.0, 0.3, "m",
     "robots within this of the opponents' goalkeeper (in its goal area) must not "
     "drive at it"},
    {"ball_standoff", &PrincipleParams::ball_standoff, 0.05, 0.6, "m",
     "a robot that may not go for the ball waits this far from it, goal side"},
    {"wall_guard", &PrincipleParams::wall_guard, 0, 1, "",
     "field robots slow down when driving into a wall"},
};

}  // namespace

SkillParams PrincipleSkillDefaults() { return SkillParams{}; }

const ParamTable& PrincipleParamTable() {
  static const ParamTable table = [] {
    const PrincipleParams defaults;
    ParamTable t;
    for (const Row& row : kRows) {
      if (const auto* d = std::get_if<double PrincipleParams::*>(&row.member)) {
        t.Double(row.name, defaults.**d, row.min, row.max, row.unit, row.help);
      } else {
        t.Bool(row.name, defaults.*std::get<bool PrincipleParams::*>(row.member),
               row.help);
      }
    }
    t.Include(SkillParamTable(PrincipleSkillDefaults()));
    return t;
  }();
  return table;
}

PrincipleParams ReadPrincipleParams(const ParamValues& values) {
  PrincipleParams p;
  for (const Row& row : kRows) {
    if (const auto* d = std::get_if<double PrincipleParams::*>(&row.member)) {
      p.** d = values.GetDouble(row.name);
    } else {
      p.*std::get<bool PrincipleParams::*>(row.member) = values.GetBool(row.name);
    }
  }
  p.skills = ReadSkillParams(values);
  return p;
}

PrincipleParams DefaultPrincipleParams() {
  return ReadPrincipleParams(PrincipleParamTable().Defaults("principle"));
}

}  // namespace pitchlab
