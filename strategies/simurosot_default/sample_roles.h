// The SimuroSot sample team's roles, re-implemented in its own style (see
// strategies/simurosot_default/sample_motion.h for the source and the conventions), and
// the team they make: the paper's "default team" of five constant roles.
//
// Frame: the sample's, i.e. the team defends the RIGHT goal (x = 93.4 in) and attacks
// towards -x; bands are in Ay = fieldBounds.top - y (inches).
//
// Differences from the sample's Goalie1/Defend/Attack2, all deliberate:
//   - every turning correction is applied in the sense that reduces the heading error.
//     The sample adds its corrections to the wheel that, with the simulator's own
//     convention (the one its Position() and Angle() use: right faster = counter-
//     clockwise), turns the robot further away; read literally, its goalkeeper spins
//     off its heading. We keep the magnitudes and fix the sense;
//   - Goalie1 compares as Defend does (the sample's Goalie1 has `Ay > Ty - 0.9` where
//     Defend has `a.y < Ty - 0.9`, which parks the goalkeeper at a post);
//   - Attack2 aims with atan2 at the adjusted point (the sample mixes the raw and the
//     adjusted dx and gets one quadrant wrong: 90 - a instead of a);
//   - pitchlab additions: the goalkeeper and defenders have a line (x) and drive back to
//     it with Position() when pushed off it; on the line but turned far from the shuttle
//     direction they first turn with Angle(); the shuttle may face either end; and at a
//     restart it takes (and at a free ball) robot 1, the robot pitchlab's referee puts
//     at the ball, plays Attack2 instead of defending, and at its goal kick the
//     goalkeeper does, as the sample's Strategy() sends one robot to the ball in its
//     restart cases; Attack2 never aims into the own goal
//     area (avoid_own_goal_area: the sample's chasers follow the ball in, and pitchlab's
//     referee gives a penalty for a second robot there).
#pragma once

#include "strategies/foreign/simurosot/sdk/simurosot_api.h"
#include "strategies/simurosot_default/sample_params.h"

namespace pitchlab::sample_team {

// The shuttle of Goalie1 and Defend: bang-bang at shuttle_speed along the robot's
// heading towards the ball's y (level within shuttle_deadband), kept inside the band
// Ay in [low, high], holding the heading at -90 degrees (or +90 with
// shuttle_either_end, whichever is nearer) by adding shuttle_heading_gain per degree of
// error to one wheel. Returns the wheel commands in `vl`, `vr` without setting them.
void Shuttle(const Robot* robot, const Environment* env, double low, double high,
             const SampleParams& p, double* vl, double* vr);
// The heading the shuttle holds for this robot (degrees): -90, or +90 when it faces
// nearer +90 and shuttle_either_end.
double ShuttleHeading(const Robot* robot, const SampleParams& p);

// The goalkeeper: Shuttle in [keeper_low, keeper_high] (the goal mouth), no wall guard.
void Goalie1(Robot* robot, const Environment* env, const SampleParams& p);
// A defender: Shuttle in [low, high], then the wall guard NearBound2.
void Defend(Robot* robot, const Environment* env, double low, double high,
            const SampleParams& p);
// The ball chaser: aims at the ball (the prediction with attack_predicts), clamped
// attack_margin_x/y inside the field bounds, attack_aim_offset behind it (+x) unless it
// is level within attack_level_band and already behind it; drives at attack_speed,
// steering by attack_steer, when facing the aim within attack_drive_angle, otherwise
// pivots on one wheel (that wheel at one unit per degree of error); then NearBound2.
// With avoid_own_goal_area (and not `may_enter_own_goal_area`, which the goalkeeper
// uses), an aim inside the own goal area grown by attack_area_clearance is replaced by
// its edge: Position() there, then Angle() to face the ball within goto_near_distance.
void Attack2(Robot* robot, const Environment* env, const SampleParams& p,
             bool may_enter_own_goal_area = false);

// pitchlab: Goalie1 / Defend on the line x = `line_x`. Off it by more than
// `return_distance`: Position() back to it, at the ball's y clamped to the band; on it
// but turned more than align_angle from the shuttle direction: Angle() (with
// shuttle_either_end); otherwise `keeper` ? Goalie1 : Defend.
void HoldLine(Robot* robot, const Environment* env, double line_x, double low,
              double high, double return_distance, bool keeper, const SampleParams& p);

// The robot that takes the current restart with Attack2, or -1: with restart_kicker,
// robot 1 (which pitchlab's referee puts at the ball) at a free ball and at our place
// kick, penalty kick or free kick (whosBall == `our_colour`); the goalkeeper (0) at our
// goal kick, as the sample's Strategy() sends home[0] to the ball then.
int RestartTaker(const Environment* env, long our_colour, const SampleParams& p);

// True at the opponents' penalty kick (whosBall neither ours nor anyone's) with
// keeper_meets_penalty: the sample's PENALTY_KICK case sends home[0] at the ball.
bool KeeperMeetsPenalty(const Environment* env, long our_colour, const SampleParams& p);

// The whole team as the paper describes the simulator's default team ("five constant
// roles"), built from the sample's helpers -- not the v1.5a sample's own Strategy(),
// which plays Goalie1, three MoonFollowOpponent and one MoonAttack and never calls
// Defend or Attack2 (strategies/simurosot_default/FIDELITY.md): PredictBall; home[0]
// the goalkeeper on its line (at the opponents' penalty, KeeperMeetsPenalty: straight
// at the predicted ball); home[1] and home[2] defenders (bands defender1 and
// defender2) on the defenders' line; home[3] and home[4] Attack2; the RestartTaker
// plays Attack2 instead (robot 1 is then labelled attacker; the goalkeeper keeps its
// label). `our_colour`
// is SIMUROSOT_BLUE_BALL or SIMUROSOT_YELLOW_BALL. Writes each robot's role (kRole*) into
// `roles` when it is not null.
void PlayDefaultTeam(Environment* env, long our_colour, const SampleParams& p,
                     int* roles = nullptr);

// Robot index -> role: 0 goalkeeper, 1-2 defender, 3-4 attacker.
inline constexpr int kRoleGoalkeeper = 0;
inline constexpr int kRoleDefender = 1;
inline constexpr int kRoleAttacker = 2;
inline constexpr int kRoleOfRobot[SIMUROSOT_PLAYERS_PER_SIDE] = {
    kRoleGoalkeeper, kRoleDefender, kRoleDefender, kRoleAttacker, kRoleAttacker};

}  // namespace pitchlab::sample_team
