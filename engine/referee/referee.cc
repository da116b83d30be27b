#include "engine/referee/referee.h"

#include <limits>
#include <stdexcept>
#include <string>

#include "engine/referee/fira_goal_kick_rule.h"
#include "engine/referee/fira_penalty_rule.h"
#include "engine/referee/fira_stalemate_rule.h"
#include "engine/referee/goal_area_attackers_rule.h"
#include "engine/referee/goal_area_defenders_rule.h"
#include "engine/referee/goal_rule.h"
#include "engine/referee/goalkeeper_charge_rule.h"
#include "engine/referee/goalkeeper_holding_rule.h"
#include "engine/referee/penalty_area_defenders_rule.h"
#include "engine/referee/stalemate_rule.h"
#include "engine/referee/wall_pin_rule.h"

namespace pitchlab {

namespace {
constexpr double kNoViolation = -1e9;  // a time long before any match
}  // namespace

const std::vector<std::string>& RefereeProfileNames() {
  static const std::vector<std::string> names = {"laws", "fira"};
  return names;
}

Referee::Referee(const MatchConfig& config) : config_(config) {
  const RefereeConfig& rc = config_.referee;
  if (!(rc.disallowed_goal_window >= 0.0)) {
    throw std::invalid_argument("referee.disallowed_goal_window must be >= 0 (s), got " +
                                std::to_string(rc.disallowed_goal_window));
  }
  auto goal = std::make_unique<GoalRule>(rc);
  goal_rule_ = goal.get();
  rules_.push_back(std::move(goal));
  if (rc.profile == RefereeProfile::kFira) {
    // The official referee's order after the goal: penalty kick, goal kick, stalemate.
    // Its rules record no violations, so no goal is ever disallowed.
    rules_.push_back(std::make_unique<FiraPenaltyRule>());
    rules_.push_back(std::make_unique<FiraGoalKickRule>());
    rules_.push_back(std::make_unique<FiraStalemateRule>(rc));
    return;
  }
  rules_.push_back(std::make_unique<GoalAreaDefendersRule>(rc));
  rules_.push_back(std::make_unique<PenaltyAreaDefendersRule>(rc));
  rules_.push_back(std::make_unique<GoalAreaAttackersRule>(rc));
  rules_.push_back(std::make_unique<GoalkeeperChargeRule>(rc));
  rules_.push_back(std::make_unique<GoalkeeperHoldingRule>(rc));
  rules_.push_back(std::make_unique<StalemateRule>(rc));
  rules_.push_back(std::make_unique<WallPinRule>(rc));
}

void Referee::UpdateLastTouch(const TickFacts& facts) {
  const WorldState& world = *facts.world;
  double nearest[kTeams];
  for (int t = 0; t < kTeams; ++t) {
    nearest[t] = std::numeric_limits<double>::infinity();
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      if ((facts.ball_touch[t] >> r) & 1u) {
        const double d = Distance(world.robots[t][r].pos, world.ball.pos);
        if (d < nearest[t]) nearest[t] = d;
      }
    }
  }
  const bool home = facts.ball_touch[kHome] != 0;
  const bool away = facts.ball_touch[kAway] != 0;
  if (home && away) {
    last_touch_team_ = nearest[kAway] < nearest[kHome] ? kAway : kHome;
  } else if (home) {
    last_touch_team_ = kHome;
  } else if (away) {
    last_touch_team_ = kAway;
  }
}

std::optional<Call> Referee::Observe(const TickFacts& facts) {
  if (facts.world == nullptr || facts.field == nullptr) {
    throw std::invalid_argument(
        "Referee::Observe: TickFacts.world and .field must be set");
  }
  UpdateLastTouch(facts);
  goal_rule_->set_last_touch_team(last_touch_team_);

  const bool in_play = facts.world->game_state == GameState::kPlay;
  std::optional<Call> call;
  unsigned recorded = 0;  // teams whose violation this tick is already recorded
  for (const auto& rule : rules_) {
    if (!in_play && rule.get() != goal_rule_) {
      rule->Reset();
      continue;
    }
    std::optional<Call> c = rule->Observe(facts);
    if (c && !call) call = c;
    const unsigned violating = rule->ViolatingTeams();
    for (int t = 0; t < kTeams; ++t) {
      // Rules are in priority order: the first violation of a team this tick is kept.
      if (((violating >> t) & 1u) && !((recorded >> t) & 1u)) {
        recorded |= 1u << t;
        last_violation_time_[t] = facts.world->time;
        last_violation_call_[t] = rule->ViolationCall(t);
      }
    }
  }

  // Own goals too: when the attackers push the goalkeeper (directly or through the
  // ball) the keeper touches the ball last, so the goal would count as the keeper's own
  // goal; the league disallows it as the attackers' (RULES.md, Disallowed goal).
  if (call && call->kind == CallKind::kGoal) {
    const int scorer = call->team;
    // Half a tick of slack makes the window exact to the nearest tick despite rounding
    // in the match clock.
    const double since = facts.world->time - last_violation_time_[scorer];
    if (since <= config_.referee.disallowed_goal_window + 0.5 * facts.dt) {
      const Call& foul = last_violation_call_[scorer];
      Call disallowed;
      disallowed.kind = CallKind::kDisallowedGoal;
      disallowed.team = scorer;
      disallowed.foul = foul.foul;
      disallowed.restart = foul.restart;
      disallowed.restart_team = foul.restart_team;
      disallowed.rule = foul.rule;  // the reason the goal does not count
      return disallowed;
    }
  }
  return call;
}

void Referee::Reset() {
  for (const auto& rule : rules_) rule->Reset();
  last_touch_team_ = -1;
  for (int t = 0; t < kTeams; ++t) {
    last_violation_time_[t] = kNoViolation;
    last_violation_call_[t] = Call{};
  }
}

}  // namespace pitchlab
