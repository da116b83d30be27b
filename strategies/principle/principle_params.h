// The parameters of `principle`, the paper's strategy (strategies/principle/README.md,
// Parameters): every distance,
// zone line, speed and tolerance it uses, declared once in one ParamTable (with the
// shared SkillParams of strategies/skills/ included) and read back into a plain struct.
//
// Frame: the team's own (it attacks towards +x, its goal line is x = -length/2). Lines in
// the home half are given as distances from the own goal line ("..._line"); spots in
// the opponent half as team-frame coordinates; y is across the field (+y left when
// attacking). Every default is either the paper's design (k1 = 0.75) or a value
// calibrated in pitchlab matches (see principle_params.cc for the notes).
#pragma once

#include "strategies/core/params.h"
#include "strategies/skills/skill_params.h"

namespace pitchlab {

struct PrincipleParams {
  // --- Fitness and tactics.
  // Weight of the ball distance in the fitness; k2 = 1 - k1.
  double k1 = 0.75;
  // x of the line between the two tactics' ball zones (m).
  double halfway_x = 0.0;
  // The ball must pass that line by this much to change the tactic (m).
  double tactic_hysteresis = 0.05;
  // Ball centre to robot centre within which a robot "has the ball" (m).
  double possession_distance = 0.09;
  // E8: the supporter must be nearer to the ball than the attacker by this much (m).
  double swap_margin = 0.06;
  // A shot counts as on target when it passes this far inside a post (m).
  double shot_margin = 0.05;
  // --- Goalkeeper.
  // Its tracking line, from the goal line (m), and its reach along it (m).
  double keeper_line = 0.05;
  double keeper_reach = 0.16;
  // Goalkeeper zone: depth from the goal line, half width (m).
  double keeper_zone_depth = 0.15;
  double keeper_zone_half_width = 0.25;
  // It clears a ball within the goal area grown by this (m) ...
  double keeper_clear_margin = 0.03;
  // ... towards this angle from +x on the ball's side, or along any line within it
  // when already lined up (rad).
  double keeper_clear_angle = 0.7;
  // --- Defense tactic.
  // The active defender passes to a waiting forward (else shoots at the goal) ...
  bool defender_pass = true;
  // ... or clears along any line within this angle of +x when lined up for it (rad).
  double defender_clear_cone = 1.0;
  // Passive defender: distance from its opponent towards the ball (m); another
  // opponent must be nearer by the margin to be marked instead (m).
  double passive_standoff = 0.15;
  double passive_switch_margin = 0.05;
  // Waiting spots of the attacker and the supporter (team frame, m).
  double attacker_wait_x = 0.40;
  double attacker_wait_y = 0.45;
  double supporter_wait_x = 0.40;
  double supporter_wait_y = -0.45;
  // --- Attack tactic.
  // Defense lines, from the own goal line (m), and their farthest |y| (m).
  double active_defense_line = 0.80;
  double active_defense_reach = 0.60;
  double passive_defense_line = 0.45;
  double passive_defense_reach = 0.40;
  // Supporter: |y| of its line along the touchline (m), the ball's |y| past the centre
  // line that moves it over (m), its distance behind the ball (m), its zone along x (m).
  double supporter_line_y = 0.45;
  double supporter_side_hysteresis = 0.10;
  double supporter_x_offset = 0.25;
  double supporter_min_x = 0.0;
  double supporter_max_x = 0.85;
  // --- League-rule guards.
  // Clearance kept outside an area a robot may not enter (m).
  double area_margin = 0.09;
  // A field robot whose position this far ahead at its velocity is in its own goal
  // area brakes (s).
  double area_lookahead = 0.25;
  // Centre distance to the opponents' goalkeeper (in its goal area) within which a
  // robot must not drive towards it (m).
  double keeper_keep_off = 0.11;
  // A robot that may not go for the ball waits this far from it, goal side (m).
  double ball_standoff = 0.25;
  // Field robots slow down when driving into a wall.
  bool wall_guard = true;

  SkillParams skills;

  double k2() const { return 1.0 - k1; }
};

// The one table: the parameters above, then SkillParamTable(PrincipleSkillDefaults()).
const ParamTable& PrincipleParamTable();
// The SkillParams defaults `principle` declares (calibrated; see the .cc).
SkillParams PrincipleSkillDefaults();
// Reads every parameter of PrincipleParamTable() from `values` (as the registry
// resolved them). Throws std::invalid_argument (from ParamValues) when one is missing.
PrincipleParams ReadPrincipleParams(const ParamValues& values);
// All defaults, for tests and tools.
PrincipleParams DefaultPrincipleParams();

}  // namespace pitchlab
