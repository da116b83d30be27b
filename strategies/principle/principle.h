// `principle`: the paper's centralized strategy, the "principle solution" (Guarnizo et
// al. 2015, strategies/principle/README.md), complete. Each tick:
//  1. the tactic from the ball's zone (tactic.h: defense in the home half, attack in the
//     opponent half, with hysteresis);
//  2. roles from the fitness and the paper's tables whenever the tactic changes and at
//     kick-off and every restart (role_assignment.h); in the attack tactic, E8 swaps
//     attacker and supporter when the supporter gets nearer to the ball;
//  3. at a restart of ours (or a free ball) the field robot nearest to the ball (the
//     goalkeeper for a goal kick) takes the tactic's ball role and plays it (a field
//     robot shoots at the goal: restart placements put it behind the ball facing that
//     way); at the opponents' restart the field robots stand still until play resumes;
//  4. each robot's behaviour for its role (behaviours.h);
//  5. the league-rule guards (rule_guards.h): one ball-goer, area limits;
//  6. the wall guard, and the labels: mode = tactic, a role per robot.
// Deterministic and RNG-free: the same views after Reset give the same commands.
#pragma once

#include <cstdint>
#include <optional>

#include "strategies/core/strategy.h"
#include "strategies/principle/behaviours.h"
#include "strategies/principle/principle_params.h"
#include "strategies/principle/role_assignment.h"
#include "strategies/principle/tactic.h"

namespace pitchlab {

// modes {"defense", "attack"} (Tactic values), roles {"goalkeeper", "active_defender",
// "passive_defender", "supporter", "attacker"} (Role values).
LabelSet PrincipleLabels();

class Principle : public Strategy {
 public:
  explicit Principle(const ParamValues& values);

  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override { return PrincipleLabels(); }

  // The state after the last Decide, for tests and tools.
  Tactic tactic() const { return tactic_.value_or(Tactic::kDefense); }
  const Roles& roles() const { return roles_; }
  const Plan& plan() const { return plan_; }
  int ball_goer() const { return ball_goer_; }          // -1: nobody goes for the ball
  int restart_robot() const { return restart_robot_; }  // -1 outside our restarts
  const PrincipleParams& principle_params() const { return p_; }

 private:
  // True on the first tick, at a new match and when a restart begins.
  bool RestartBegins(const TeamView& view) const;
  // The robot that plays the ball at a restart of ours: the goalkeeper for a goal kick,
  // else the field robot nearest to the ball (lowest index on ties).
  static int RestartRobot(const TeamView& view);
  Intent RoleIntent(const TeamView& view, int robot, Tactic tactic);

  PrincipleParams p_;
  TacticSelector selector_;
  std::optional<Tactic> tactic_;
  Roles roles_{};
  BehaviourMemory memory_;
  Plan plan_{};
  int ball_goer_ = -1;
  int restart_robot_ = -1;
  bool started_ = false;
  GameState last_state_ = GameState::kPlay;
  std::int64_t last_tick_ = 0;
};

}  // namespace pitchlab
