// The behaviours of the paper's five roles (strategies/principle/README.md, Role
// behaviours), one function per role and
// tactic, each returning an Intent: the wheel command plus what the robot is going for,
// so the league-rule guards (rule_guards.h) can check and correct the plan before it is
// sent. Team frame (attacks towards +x); the functions are deterministic and read no
// state but the BehaviourMemory they are given.
//
//   goalkeeper.cc     goalkeeper (both tactics)
//   defense_roles.cc  defense tactic: active defender, passive defender, the two
//                     forwards (attacker, supporter) waiting in the offensive zone
//   attack_roles.cc   attack tactic: the two defenders on their lines, the supporter
//                     along the touchline, the attacker
//   ball_play.cc      what the roles going for the ball share
#pragma once

#include <array>
#include <functional>

#include "engine/field_geometry.h"
#include "engine/team.h"
#include "strategies/principle/principle_params.h"
#include "strategies/principle/role_assignment.h"

namespace pitchlab {

struct Intent {
  WheelCommand wheels;
  Vec2 target;                 // where the robot is heading (m); the ball point for a
                               //   robot going for the ball
  bool goes_for_ball = false;  // it is trying to play the ball
  bool guarded = false;        // a rule guard replaced the behaviour's command
};
using Plan = std::array<Intent, kRobotsPerTeam>;

// What behaviours remember between ticks; cleared by the strategy's Reset.
struct BehaviourMemory {
  int marked_opponent = -1;  // passive defender's opponent (index into view.them)
  int supporter_side = 0;  // attack: side (+1 / -1 in y) of the supporter's line; 0 unset
};

// ----- Shared ball play (ball_play.cc) -----

// Where a robot going for the ball wants to send it: `preferred` (a pass, the goal, a
// clearing point), unless the line from the robot through the ball already sends the
// ball somewhere `acceptable` (a function of the ball point and that unit direction):
// then it shoots along that line at once instead of going round the ball to line up.
// The choices made below copy what they need, so they may outlive the view.
struct ShotChoice {
  Vec2 preferred;
  std::function<bool(Vec2 ball, Vec2 direction)> acceptable;
};

// Ball possession: the ball's centre is within possession_distance of the robot's.
bool HasPossession(const TeamView& view, int robot, const PrincipleParams& p);
// True when command `w` drives robot `robot` into a teammate: one within avoid_radius,
// ahead in the direction of motion, less than a robot's width off its path.
bool TeammateInTheWay(const TeamView& view, int robot, const WheelCommand& w,
                      const PrincipleParams& p);
// The point the kick of robot `robot` at `ball` aims at, by `choice` (see ShotChoice).
Vec2 ShotTarget(const TeamView& view, int robot, Vec2 ball, const ShotChoice& choice);
// Goes for the ball and drives it to ShotTarget: without possession it heads for where
// it can meet the ball (PredictInterception), with possession for the ball itself; the
// kick lines up behind it when needed (KickBall). With a teammate in the way it walks
// round it (GoToPointAvoiding) instead.
Intent GoForBall(const TeamView& view, int robot, const ShotChoice& choice,
                 const PrincipleParams& p);
// A direction within `cone` (rad) of +x: forward, into the opponents' half.
bool Forward(Vec2 direction, double cone);
// A shot from `ball` along `direction` (unit) that crosses the opponents' goal line
// (x = +length/2) within the goal mouth narrowed by `shot_margin` (m) on each side.
bool OnTarget(const FieldGeometry& field, Vec2 ball, Vec2 direction, double shot_margin);

// ----- Goalkeeper (goalkeeper.cc) -----

// The goalkeeper zone: x from the goal line to keeper_zone_depth in front of it, |y| up
// to keeper_zone_half_width.
Rect GoalkeeperZone(const TeamView& view, const PrincipleParams& p);
// x of the goalkeeper's tracking line (parallel to the goal line).
double GoalkeeperLineX(const TeamView& view, const PrincipleParams& p);
// True when the ball is in the own goal area grown by keeper_clear_margin, or by
// area_margin if that is more (field robots keep that far out of it), and still in the
// field: the goalkeeper clears it.
bool GoalkeeperClears(const TeamView& view, const PrincipleParams& p);
// The point the clearing kick aims at when the keeper is not lined up for a clearance:
// up the field at keeper_clear_angle from +x, towards the ball's side (+y for a ball on
// the centre line).
Vec2 ClearingTarget(const TeamView& view, const PrincipleParams& p);
// ClearingTarget, or any shot within keeper_clear_angle of +x when the keeper is
// already lined up for one (it is usually goal side of the ball: it pushes it out).
ShotChoice KeeperClearance(const TeamView& view, const PrincipleParams& p);
// Clears the ball when GoalkeeperClears; else, outside its zone, goes back into it;
// inside, tracks the ball on its line, clamped to +-keeper_reach (the goal mouth).
Intent GoalkeeperIntent(const TeamView& view, const PrincipleParams& p);

// ----- Defense tactic (defense_roles.cc) -----

// Where the active defender shoots: with defender_pass, the forward (attacker or
// supporter) in the offensive zone (x > halfway_x) nearest to the ball, else the
// attacker's waiting spot; without, the opponents' goal centre.
Vec2 DefenderShotTarget(const TeamView& view, const Roles& roles,
                        const PrincipleParams& p);
// A clearing shot: at `preferred`, or at once along any line within
// defender_clear_cone of +x the robot is already lined up for; in its own penalty
// area (grown by area_margin) along any line away from its goal centre.
ShotChoice Clearance(const TeamView& view, Vec2 preferred, const PrincipleParams& p);
// Goes for the ball and shoots it into the offensive zone (Clearance towards
// DefenderShotTarget).
Intent ActiveDefenderDefense(const TeamView& view, int robot, const Roles& roles,
                             const PrincipleParams& p);
// The opponent the passive defender marks: the one nearest to it, leaving out the
// opponent nearest to the ball (the passer). The previously marked one (`previous`,
// -1 for none) is kept unless another is nearer by passive_switch_margin.
int MarkedOpponent(const TeamView& view, int robot, int previous,
                   const PrincipleParams& p);
// The marking point: on the segment from opponent `opponent` towards the ball,
// passive_standoff from the opponent (at most halfway to the ball).
Vec2 MarkingPoint(const TeamView& view, int opponent, const PrincipleParams& p);
// Goes to the marking point of the marked opponent, keeping clear of robots.
Intent PassiveDefenderDefense(const TeamView& view, int robot, const PrincipleParams& p,
                              BehaviourMemory& memory);
// The waiting spot of the attacker or the supporter in the defense tactic.
Vec2 WaitingSpot(Role role, const PrincipleParams& p);
// Goes to its waiting spot in the offensive zone and waits there facing the ball.
Intent ForwardWaits(const TeamView& view, int robot, Role role, const PrincipleParams& p);

// ----- Attack tactic (attack_roles.cc) -----

// x of the line of the active or passive defender in the attack tactic.
double DefenseLineX(const TeamView& view, Role role, const PrincipleParams& p);
// Holds its defense line (active: nearer the halfway line; passive: nearer the goal),
// following the ball parallel to the goal line.
Intent DefenderHoldsLine(const TeamView& view, int robot, Role role,
                         const PrincipleParams& p);
// The supporter's point: on its line parallel to the touchline (|y| = supporter_line_y,
// on the side away from the ball, switching with hysteresis), supporter_x_offset behind
// the ball, within [supporter_min_x, supporter_max_x]. Updates memory.supporter_side.
Vec2 SupporterPoint(const TeamView& view, const PrincipleParams& p,
                    BehaviourMemory& memory);
Intent SupporterAttack(const TeamView& view, int robot, const PrincipleParams& p,
                       BehaviourMemory& memory);
// True when a shot from `ball` along `direction` (unit) passes within `clearance` (m) of
// `obstacle`, ahead of the ball.
bool ShotBlockedBy(Vec2 ball, Vec2 direction, Vec2 obstacle, double clearance);
// A shot at the opponents' goal: at its centre, or along the robot's line through the
// ball when that is OnTarget and not blocked by their goalkeeper (rule_guards.h,
// TheirGoalkeeper).
ShotChoice GoalShot(const TeamView& view, const PrincipleParams& p);
// Intercepts the ball and, with possession, shoots at the opponents' goal (GoalShot).
Intent AttackerAttack(const TeamView& view, int robot, const PrincipleParams& p);

}  // namespace pitchlab
