// Thresholds of the referee's rules. Defaults follow the 2018 SimuroSot automatic
// referee (engine/referee/RULES.md, 2018 automatic referee thresholds) where it gives
// numbers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pitchlab {

// Which referee judges the match (engine/referee/RULES.md, Referee profiles):
//  laws  the MiroSot laws as written (the rules below, with their persistence windows,
//        disallowed goals, wall pins and goalkeeper holding);
//  fira  the automatic referee of FIRA's own platform (fira-simurosot/Referee), rule for
//        rule: goals first (never disallowed), then penalty kicks, goal kicks and its
//        10 s stalemate, each on a single tick; of the keys below only stalemate_time
//        (its stalemate's span) and restart_state_time apply to it.
enum class RefereeProfile : std::uint8_t { kLaws, kFira };
// "laws", "fira": RefereeProfile's names in its order.
const std::vector<std::string>& RefereeProfileNames();

struct RefereeConfig {
  RefereeProfile profile = RefereeProfile::kLaws;
  // An area violation (too many robots in an area) must persist this many decision
  // ticks before it is called; >= 2 defenders in their own goal area is called at once.
  int area_persistence_ticks = 20;
  // Stalemate: the ball counts as "still" while it moves at most this far per tick (m)...
  double stalemate_ball_step = 0.005;
  // ...and a stalemate is called once it has been still this long (s).
  double stalemate_time = 10.0;
  // Ball pinned against a wall: within this distance of a wall (m), a robot touching
  // it, for this many ticks -> free ball.
  double wall_pin_distance = 0.08;
  int wall_pin_ticks = 50;
  // An attacker touching the goalkeeper while the goalkeeper is in its own goal area,
  // for this many ticks, is "pushing the goalkeeper" -> goal kick...
  int goalkeeper_charge_ticks = 10;
  // ...or pressing the ball against it: the ball's centre within this of both robots'
  // centres (m; the ball at each one's body: touching a face at 0.059 m, a corner at
  // 0.074 m, with 2 cm to spare).
  double charge_ball_distance = 0.08;
  // ...for at least this many consecutive ticks (a push, not the touch of a shot).
  int charge_squeeze_ticks = 5;
  // ...or pressed while the goalkeeper moves back towards its goal line at least this
  // fast (m/s): rammed in. A keeper shuttling along its line moves across, not back.
  double charge_knock_speed = 0.3;
  // A goalkeeper holding the ball in its own goal area (ball centre in the area and
  // within goalkeeper_hold_distance (m) of the keeper's centre) for more than
  // goalkeeper_hold_time (s) -> penalty kick for the opponents. 0.08 m: the ball at the
  // keeper's body (touching a face at 0.059 m, a corner at 0.074 m) with 2 cm to spare.
  double goalkeeper_hold_time = 10.0;
  double goalkeeper_hold_distance = 0.08;
  // A goal scored by a team within this time after its own (possibly not yet called)
  // foul is disallowed (s).
  double disallowed_goal_window = 1.0;
  // How long the restart state is shown to teams before play resumes, unless the ball
  // is touched earlier (s).
  double restart_state_time = 1.0;

  friend bool operator==(const RefereeConfig&, const RefereeConfig&) = default;
};

}  // namespace pitchlab
