// The referee: the league's rules as a list of small Rule objects (one per file under
// engine/referee/), checked in priority order every tick. Goals come first, then fouls,
// then stalemates. A goal scored by a team within RefereeConfig::disallowed_goal_window
// of its own violation is disallowed and replaced by the restart for that foul.
//
// RefereeConfig::profile picks the rule list: `laws` (below) or `fira`, FIRA's
// automatic referee: goal (its box test), fira_penalty, fira_goal_kick, fira_stalemate
// (engine/referee/fira_*_rule.h). Its rules record no violations, so under it no goal
// is disallowed; the clock, the last touch, the restart state and Reset work the same.
//
// Details fixed here (engine/referee/referee.cc):
//  - Rules, in priority order: goal, goal_area_defenders, penalty_area_defenders,
//    goal_area_attackers, goalkeeper_charge, goalkeeper_holding, stalemate, wall_pin.
//    During play every rule is observed every tick, so all persistence counters advance
//    even when a higher rule fires.
//  - Only the goal rule is observed while a restart is shown (game_state != kPlay); the
//    other rules are reset on such ticks, so their persistence windows start when play
//    resumes and a restart placement can never be penalised.
//  - Last touch: updated from TickFacts::ball_touch before the rules look at the tick.
//    When robots of both teams touch the ball in one tick, the team whose touching robot
//    is nearest to the ball centre after the step touched last; an exact tie goes to
//    home (team 0).
//  - Violations (Rule::ViolatingTeams, persisted or not) record the team's latest
//    violation time and the call of the highest-priority rule it violates. A goal
//    credited to team T (the team attacking that goal) is disallowed when T violated
//    within disallowed_goal_window seconds (to the nearest tick, the goal's tick
//    included), whoever touched the ball last: a goal the attackers push in through the
//    goalkeeper would otherwise be the keeper's own goal. The call is then
//    kDisallowedGoal with team T (never an own goal), the foul and the restart of T's
//    violation. A foul of the conceding team never cancels a goal against it.
//  - Reset() forgets the rules' counters, the last touch and the recorded violations:
//    after a restart, nothing from before it counts.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "engine/match_config.h"
#include "engine/referee/call.h"
#include "engine/referee/rule.h"
#include "engine/tick_facts.h"

namespace pitchlab {

class GoalRule;

class Referee {
 public:
  explicit Referee(const MatchConfig& config);
  // Observes one tick after the physics step. Returns the call that stops play, with its
  // restart filled in, or nothing while play goes on.
  // Throws std::invalid_argument if facts.world or facts.field is null.
  std::optional<Call> Observe(const TickFacts& facts);
  // Forget every rule's counters; called after each restart.
  void Reset();
  // Team whose robot touched the ball last (-1 before any touch); used for own goals.
  int last_touch_team() const { return last_touch_team_; }

 private:
  MatchConfig config_;
  std::vector<std::unique_ptr<Rule>> rules_;  // in priority order
  int last_touch_team_ = -1;
  // Match time of each team's latest violation (for disallowed goals), or < 0.
  double last_violation_time_[kTeams] = {-1e9, -1e9};
  Call last_violation_call_[kTeams];
  GoalRule* goal_rule_ = nullptr;  // rules_[0], fed the last touch before each tick

  void UpdateLastTouch(const TickFacts& facts);
};

}  // namespace pitchlab
