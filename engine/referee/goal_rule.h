// Goal: the whole ball over the goal line, between the posts (engine/referee/RULES.md,
// Goal).
//
// Concretely, for the goal at x = s * length/2 (s = +-1), a goal is scored when the
// ball centre is at least one ball radius behind the line (s * x >= length/2 + radius:
// no part of the ball is left on the field side), its |y| <= goal_width/2 (between the
// posts; inside the goal box a ball centre can only be there anyway, the test guards
// scripted or tunnelled positions) and it is not deeper than the goal box
// (s * x <= length/2 + goal_depth). The 2018 referee used 2.5 cm for the first test,
// a little more than our 2.135 cm radius.
//
// The goal is credited to the team attacking that goal. It is an own goal when the
// last team to touch the ball (set_last_touch_team, from the Referee) is the team whose
// goal it is; with no touch since the last restart it is an ordinary goal. The restart
// is a kick-off for the conceding team.
//
// Under referee.profile = fira the test is the official referee's (FiraGoalEntered):
// the ball's circle strictly inside the goal box, whose lower edge the official code
// moves out by the radius instead of in (RULES.md, The fira profile: the asymmetric
// goal box), so  length/2 + r < s * x < length/2 + goal_depth - r  and
// -goal_width/2 - r < y < goal_width/2 - r.
#pragma once

#include "engine/referee/referee_config.h"
#include "engine/referee/rule.h"

namespace pitchlab {

class GoalRule : public Rule {
 public:
  explicit GoalRule(const RefereeConfig& config);
  const char* Name() const override { return "goal"; }
  std::optional<Call> Observe(const TickFacts& facts) override;
  void Reset() override {}

  // The team whose robot touched the ball last (-1: none since the last restart).
  void set_last_touch_team(int team) { last_touch_team_ = team; }

  // Sign (+-1) of the goal the ball is wholly inside, 0 if none. Pure geometry.
  static int GoalEntered(const FieldGeometry& field, Vec2 ball, double ball_radius);
  // The same by the official referee's box (above).
  static int FiraGoalEntered(const FieldGeometry& field, Vec2 ball, double ball_radius);

 private:
  bool fira_ = false;
  int last_touch_team_ = -1;
};

}  // namespace pitchlab
