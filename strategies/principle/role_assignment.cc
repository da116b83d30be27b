#include "strategies/principle/role_assignment.h"

#include <algorithm>

#include "strategies/skills/field.h"

namespace pitchlab {
namespace {

constexpr std::array<Role, kFieldPlayers> kDefenseTable = {
    Role::kActiveDefender, Role::kPassiveDefender, Role::kSupporter, Role::kAttacker};
constexpr std::array<Role, kFieldPlayers> kAttackTable = {
    Role::kAttacker, Role::kSupporter, Role::kActiveDefender, Role::kPassiveDefender};

}  // namespace

const char* RoleName(Role r) {
  switch (r) {
    case Role::kGoalkeeper:
      return "goalkeeper";
    case Role::kActiveDefender:
      return "active_defender";
    case Role::kPassiveDefender:
      return "passive_defender";
    case Role::kSupporter:
      return "supporter";
    case Role::kAttacker:
      return "attacker";
  }
  return "?";
}

const std::array<Role, kFieldPlayers>& RoleTable(Tactic tactic) {
  return tactic == Tactic::kAttack ? kAttackTable : kDefenseTable;
}

Role BallRole(Tactic tactic) {
  return tactic == Tactic::kAttack ? Role::kAttacker : Role::kActiveDefender;
}

double Fitness(Vec2 player, Vec2 ball, Vec2 opponent_goal_centre, double k1) {
  return k1 * Distance(ball, player) +
         (1.0 - k1) * Distance(opponent_goal_centre, player);
}

std::array<int, kFieldPlayers> RankByFitness(const TeamView& view, double k1) {
  const Vec2 goal = TheirGoalCentre(view);
  std::array<double, kRobotsPerTeam> f{};
  std::array<int, kFieldPlayers> order{};
  for (int i = 1; i < kRobotsPerTeam; ++i) {
    f[i] = Fitness(view.us[i].pos, view.ball.pos, goal, k1);
    order[i - 1] = i;
  }
  // Stable on equal f: indices start in increasing order.
  std::stable_sort(order.begin(), order.end(),
                   [&f](int a, int b) { return f[a] < f[b]; });
  return order;
}

Roles AssignRoles(Tactic tactic, const TeamView& view, double k1) {
  Roles roles{};
  roles[0] = Role::kGoalkeeper;
  const auto order = RankByFitness(view, k1);
  const auto& table = RoleTable(tactic);
  for (int rank = 0; rank < kFieldPlayers; ++rank) roles[order[rank]] = table[rank];
  return roles;
}

int RobotWithRole(const Roles& roles, Role role) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (roles[i] == role) return i;
  }
  return -1;
}

bool SupporterOvertakes(const TeamView& view, const Roles& roles, double margin) {
  const int attacker = RobotWithRole(roles, Role::kAttacker);
  const int supporter = RobotWithRole(roles, Role::kSupporter);
  if (attacker < 0 || supporter < 0) return false;
  const double d_attacker = Distance(view.us[attacker].pos, view.ball.pos);
  const double d_supporter = Distance(view.us[supporter].pos, view.ball.pos);
  return d_supporter + margin < d_attacker;
}

void GiveRole(Roles& roles, int robot, Role role) {
  if (robot <= 0 || robot >= kRobotsPerTeam) return;
  const int holder = RobotWithRole(roles, role);
  if (holder < 0 || holder == robot) return;
  roles[holder] = roles[robot];
  roles[robot] = role;
}

}  // namespace pitchlab
