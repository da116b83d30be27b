#include "strategies/principle/principle.h"

#include "strategies/core/registry.h"
#include "strategies/principle/rule_guards.h"
#include "strategies/skills/skills.h"

namespace pitchlab {

LabelSet PrincipleLabels() {
  LabelSet labels;
  for (Tactic t : {Tactic::kDefense, Tactic::kAttack}) {
    labels.modes.push_back(TacticName(t));
  }
  for (int r = 0; r < kRoleCount; ++r) {
    labels.roles.push_back(RoleName(static_cast<Role>(r)));
  }
  return labels;
}

Principle::Principle(const ParamValues& values)
    : Strategy(values),
      p_(ReadPrincipleParams(values)),
      selector_(p_.halfway_x, p_.tactic_hysteresis) {
  Reset(0);
}

void Principle::Reset(std::uint64_t /*seed*/) {
  selector_.Reset();
  tactic_.reset();
  roles_ = {};
  memory_ = {};
  plan_ = {};
  ball_goer_ = -1;
  restart_robot_ = -1;
  started_ = false;
  last_state_ = GameState::kPlay;
  last_tick_ = 0;
}

bool Principle::RestartBegins(const TeamView& view) const {
  if (!started_ || view.tick < last_tick_) return true;
  return view.game_state != GameState::kPlay && view.game_state != last_state_;
}

int Principle::RestartRobot(const TeamView& view) {
  if (view.game_state == GameState::kGoalKick) return 0;
  int best = 1;
  for (int r = 2; r < kRobotsPerTeam; ++r) {
    if (Distance(view.us[r].pos, view.ball.pos) <
        Distance(view.us[best].pos, view.ball.pos)) {
      best = r;
    }
  }
  return best;
}

Intent Principle::RoleIntent(const TeamView& view, int robot, Tactic tactic) {
  const Role role = roles_[robot];
  if (role == Role::kGoalkeeper) return GoalkeeperIntent(view, p_);
  if (tactic == Tactic::kDefense) {
    switch (role) {
      case Role::kActiveDefender:
        return ActiveDefenderDefense(view, robot, roles_, p_);
      case Role::kPassiveDefender:
        return PassiveDefenderDefense(view, robot, p_, memory_);
      default:
        return ForwardWaits(view, robot, role, p_);
    }
  }
  switch (role) {
    case Role::kAttacker:
      return AttackerAttack(view, robot, p_);
    case Role::kSupporter:
      return SupporterAttack(view, robot, p_, memory_);
    default:
      return DefenderHoldsLine(view, robot, role, p_);
  }
}

TeamCommand Principle::Decide(const TeamView& view) {
  const bool restart = RestartBegins(view);
  if (restart) selector_.Reset();  // a placed ball is a fresh situation: no hysteresis
  const Tactic tactic = selector_.Update(view.ball.pos.x);
  const bool in_restart = view.game_state != GameState::kPlay;
  const bool our_restart = in_restart && view.restart_owner != RestartOwner::kThem;

  if (restart || tactic_ != tactic) {
    roles_ = AssignRoles(tactic, view, p_.k1);
    memory_ = {};
  } else if (tactic == Tactic::kAttack && !in_restart &&
             SupporterOvertakes(view, roles_, p_.swap_margin)) {
    // E8 (not during a restart: the designated robot keeps the ball role).
    GiveRole(roles_, RobotWithRole(roles_, Role::kSupporter), Role::kAttacker);
  }
  tactic_ = tactic;
  if (!our_restart) {
    restart_robot_ = -1;
  } else {
    // Chosen once per restart, then kept (another robot may get nearer meanwhile).
    if (restart || restart_robot_ < 0) restart_robot_ = RestartRobot(view);
    GiveRole(roles_, restart_robot_, BallRole(tactic));  // no-op for the goalkeeper
  }

  for (int r = 0; r < kRobotsPerTeam; ++r) plan_[r] = RoleIntent(view, r, tactic);
  if (our_restart && restart_robot_ > 0) {
    // The restart's kicker (kick-off, penalty, free ball, free kick) shoots at the goal:
    // the engine places it behind the ball facing that way, so it needs no lining up.
    plan_[restart_robot_] = GoForBall(view, restart_robot_, GoalShot(view, p_), p_);
  }
  if (in_restart && !our_restart) {
    // The opponents' restart: the field robots keep the places the referee gave them.
    for (int r = 1; r < kRobotsPerTeam; ++r) plan_[r] = Intent{{}, view.us[r].pos};
  }

  int preferred = RobotWithRole(roles_, BallRole(tactic));
  if (our_restart) preferred = restart_robot_;
  if (plan_[0].goes_for_ball) preferred = 0;  // the goalkeeper clears its goal area
  ball_goer_ = GuardBallGoers(view, preferred, plan_, p_);
  GuardAreas(view, ball_goer_, plan_, p_);
  GuardTheirGoalkeeper(view, plan_, p_);

  TeamCommand cmd;
  cmd.mode = static_cast<std::uint8_t>(tactic);
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    WheelCommand w = plan_[r].wheels;
    if (p_.wall_guard && r > 0) w = WallGuard(view, r, w, p_.skills);
    cmd.wheels[r] = ClampWheels(w, view.max_wheel_speed);
    cmd.roles[r] = static_cast<std::uint8_t>(roles_[r]);
  }
  started_ = true;
  last_state_ = view.game_state;
  last_tick_ = view.tick;
  return cmd;
}

PITCHLAB_REGISTER_STRATEGY(
    Principle, "principle",
    "the paper's principle solution: defense/attack tactics by ball "
    "zone, fitness-based roles, league-rule guards",
    PrincipleParamTable());

}  // namespace pitchlab
