// The paper's role assignment. Robot 0 is always the goalkeeper; the four field players
// are ranked by their fitness
//
//   f = k1 * |ball - p| + (1 - k1) * |opponent goal centre - p|      (m)
//
// (lower = nearer to the ball and to the opponents' goal), ties broken by the lower
// robot index so the ranking is deterministic, and the ranks are mapped to roles by the
// paper's tables:
//
//   tactic   | min f           | 2nd min f        | 2nd max f        | max f
//   defense  | active defender | passive defender | supporter        | attacker
//   attack   | attacker        | supporter        | active defender  | passive defender
//
// Inside the attack tactic, event E8 swaps attacker and supporter when the supporter
// becomes nearer to the ball than the attacker (by a margin, so they do not swap every
// tick).
#pragma once

#include <array>
#include <cstdint>

#include "engine/team.h"
#include "strategies/principle/tactic.h"

namespace pitchlab {

// The values are the indices of the labels principle reports (its LabelSet's roles).
enum class Role : std::uint8_t {
  kGoalkeeper = 0,
  kActiveDefender = 1,
  kPassiveDefender = 2,
  kSupporter = 3,
  kAttacker = 4,
};
inline constexpr int kRoleCount = 5;
inline constexpr int kFieldPlayers = kRobotsPerTeam - 1;

// "goalkeeper", "active_defender", "passive_defender", "supporter", "attacker".
const char* RoleName(Role r);

using Roles = std::array<Role, kRobotsPerTeam>;

// The role table of `tactic`: entry i is the role of the field player of fitness rank i
// (0 = min f, 3 = max f).
const std::array<Role, kFieldPlayers>& RoleTable(Tactic tactic);

// The role that goes for the ball in `tactic` (active defender / attacker).
Role BallRole(Tactic tactic);

// f for a player at `player` (m).
double Fitness(Vec2 player, Vec2 ball, Vec2 opponent_goal_centre, double k1);

// Field robot indices (1..4) in increasing fitness, ties by index.
std::array<int, kFieldPlayers> RankByFitness(const TeamView& view, double k1);

// Roles for every robot: robot 0 the goalkeeper, the others from the table.
Roles AssignRoles(Tactic tactic, const TeamView& view, double k1);

// The robot holding `role` (-1 when none does).
int RobotWithRole(const Roles& roles, Role role);

// E8: true when the supporter is nearer to the ball than the attacker by more than
// `margin` (m). False when either role is missing.
bool SupporterOvertakes(const TeamView& view, const Roles& roles, double margin);

// Gives `role` to `robot` and the robot's former role to the former holder of `role`
// (a swap, so the set of roles is kept). No-op for robot 0 or when nobody holds `role`.
void GiveRole(Roles& roles, int robot, Role role);

}  // namespace pitchlab
