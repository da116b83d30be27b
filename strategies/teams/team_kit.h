// What the built-in teams beyond `principle` (counter, zone, assign) share: they play
// the ball, keep goal and obey the league's rules with principle's parts
// (strategies/principle/behaviours.h: GoForBall, GoalShot, Clearance,
// GoalkeeperIntent; rule_guards.h: one ball-goer, the area limits, hands off their
// goalkeeper), so each differs from principle only in how it shares out the field
// robots -- its style -- and in its declared defaults.
//
// The parts read a PrincipleParams. A team declares the few of its fields it exposes
// with TeamKitTable() (principle's own declarations, copied by name from
// PrincipleParamTable()) and reads them back with ReadTeamKit(); every other field
// keeps principle's default.
#pragma once

#include <array>
#include <cstdint>

#include "strategies/core/strategy.h"
#include "strategies/principle/behaviours.h"
#include "strategies/principle/principle_params.h"

namespace pitchlab {

// possession_distance, shot_margin, keeper_line, keeper_reach, keeper_clear_angle,
// defender_clear_cone, area_margin, ball_standoff, keeper_keep_off (principle's
// defaults; keeping further off their goalkeeper -- 0.16 and 0.22 m were tried --
// cost counter and assign more goals than charges), wall_guard, restart_follow_up
// (RestartTracker), then SkillParamTable(skill_defaults).
ParamTable TeamKitTable(const SkillParams& skill_defaults);
// DefaultPrincipleParams() with the fields of TeamKitTable() read from `values`.
PrincipleParams ReadTeamKit(const ParamValues& values);
// restart_follow_up (s) as declared by TeamKitTable().
double ReadRestartFollowUp(const ParamValues& values);

// Restarts, as principle plays them: at a restart of ours (or a free ball) the field
// robot nearest to the ball when the restart begins (lowest index on ties; the
// goalkeeper for a goal kick) plays it, a field robot shooting at the goal; at the
// opponents' restart the field robots keep their places until play resumes. Beyond
// principle, the kicker follows its shot up: for `follow_up` seconds after play
// resumes it keeps going for the ball (whatever its role), so a kicker from the back
// does not leave a rebound in front of their goal to run back to its post.
class RestartTracker {
 public:
  explicit RestartTracker(double follow_up = 0.0) : follow_up_(follow_up) {}
  void Reset();
  // Call once per Decide, first. True when a restart begins (or the match does).
  bool Update(const TeamView& view);
  // The robot that plays our restart, or follows its kick up (a field robot); -1
  // outside our restarts and their follow-up.
  int restart_robot() const { return restart_robot_ >= 0 ? restart_robot_ : follower_; }
  // Overrides `plan` for the restart going on or its follow-up (else nothing).
  void Apply(const TeamView& view, Plan& plan, const PrincipleParams& p) const;

 private:
  double follow_up_ = 0.0;  // (s)
  bool started_ = false;
  GameState last_state_ = GameState::kPlay;
  std::int64_t last_tick_ = 0;
  int restart_robot_ = -1;
  int kicker_ = -1;             // the field robot of our last restart (-1: none)
  std::int64_t play_from_ = 0;  // tick at which play resumed after it
  int follower_ = -1;           // kicker_ while its follow-up lasts
};

// The end of every tick, as principle's: the ball-goer guard (`preferred` first; the
// goalkeeper when it clears; the restart robot at our restart), the area guards, hands
// off their goalkeeper; then one more guard of the own penalty area, on the robots in
// it rather than those wanting to be (more than two field robots inside: the extra
// ones leave, and none comes in while two are); then the wall guard and the clamp,
// with the labels. Returns the
// command; `ball_goer` (if not null) gets the robot left going for the ball (-1: none).
TeamCommand FinishPlan(const TeamView& view, int preferred, Plan& plan,
                       const PrincipleParams& p, std::uint8_t mode,
                       const std::array<std::uint8_t, kRobotsPerTeam>& roles,
                       int* ball_goer = nullptr);

// A robot going to `target` and keeping clear of the others (GoToPointAvoiding); when
// there and `face_ball`, it turns to face the ball.
Intent MoveTo(const TeamView& view, int robot, Vec2 target, const PrincipleParams& p,
              bool face_ball = false);

// `target` moved out of the own penalty area grown by area_margin (PushOut,
// rule_guards.h), for the targets of robots that do not play the ball: the guards
// admit two field robots there, and the ball-goer is one.
Vec2 OutsideOwnPenaltyArea(const TeamView& view, Vec2 target, const PrincipleParams& p);

// Of the robots `candidates` (indices into view.us, -1 entries skipped), the one
// nearest to `point`; `current` (if among them) is kept unless another is nearer by
// more than `margin` (m). Lowest position in `candidates` on ties; -1 if none.
int NearestRobot(const TeamView& view, const std::array<int, 2>& candidates, Vec2 point,
                 int current, double margin);

// +1 or -1: the side (sign of y) of `y`, kept at `current` (+1 / -1; 0 = unset) until
// `y` is past `hysteresis` (m) on the other side.
int SideOf(double y, int current, double hysteresis);

}  // namespace pitchlab
