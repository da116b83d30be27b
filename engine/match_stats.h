// Per-team match statistics. Each is defined here, once. "Own half" of team t in half h
// is the half with x * AttackSign(t, h) < 0 (a ball exactly on the halfway line is in
// nobody's half); its opponents' goal line is x = AttackSign(t, h) * length / 2.
//  goals            kGoal calls crediting the team (Call::team), including the
//                   opponents' own goals.
//  own_goals        goals the team put into its own net: kGoal calls crediting the
//                   opponent with Call::own_goal set (the last robot to touch the ball
//                   before it crossed the line was one of this team's).
//  disallowed_goals kDisallowedGoal calls against the team: goals it would have scored,
//                   disallowed for its own foul.
//  fouls[k]         fouls of kind k (FoulKind, Call::foul) called against the team: its
//                   kFoul calls, plus the foul behind each of its disallowed goals (the
//                   restart is that foul's, so the foul is called then).
//  fouls_total      the sum of fouls[k] over every kind (TotalFouls()): derived, not
//                   stored.
//  stalemates       stalemates (kFreeBall and kGoalAreaStalemate calls) charged to the
//                   team by StatsConfig::stalemates (engine/stats_config.h):
//                   - "pinning" (default): to each team with a robot whose centre is
//                     within StatsConfig::pin_distance of the ball's in the tick of the
//                     call (before the restart places the ball): the robots blocking it,
//                     so both teams when both block it, nobody when nobody is near (a
//                     ball left still).
//                   - "half": while the ball was in the team's own half: a kFreeBall
//                     call whose Call::spot lies there, or a kGoalAreaStalemate call in
//                     the team's own goal area (Call::team; that area lies in its own
//                     half).
//                   - "nobody": to no team ("fouls_and_stalemates" is then the fouls).
//  Control (for possession and passes): in a tick, the robot nearest to the ball
//                   controls it when its centre is within StatsConfig::control_distance
//                   of the ball's and strictly nearer than every opponent (of equally
//                   near teammates the lowest-numbered). Touching is not needed, and
//                   does not add anything: a touching robot is within 0.074 m (half its
//                   diagonal plus the ball radius) and so within the default 0.10 m;
//                   when both teams are exactly equally near nobody controls it.
//  possession       share (0..1) of the ticks counted for some team: ticks of the team
//                   / ticks of both teams (0 when no tick counted). Which team a tick
//                   counts for is StatsConfig::possession:
//                   - "control" (default): the team in control; when no robot is that
//                     near, the last controlling team keeps it (a ball in flight after a
//                     kick is still the kicker's). A contested tick (both teams exactly
//                     equally near, within the distance) counts for nobody and leaves
//                     the last controller unchanged.
//                   - "last_touch": the team that touched the ball last (TickFacts::
//                     ball_touch); a tick in which both teams touch it counts for nobody
//                     and leaves the last toucher unchanged.
//                   - "nearest_team": the team whose nearest robot is strictly nearer to
//                     the ball than every opponent, at any distance (equal: nobody).
//                   For "control" and "last_touch", ticks before the first control
//                   (touch) count for nobody, and so do ticks after a call until a team
//                   controls (touches) the ball again (a restart places the ball: nobody
//                   carries possession over).
//  passes           successful passes, by StatsConfig::passes:
//                   - "control" (default): a robot controls the ball, and the next robot
//                     of either team to control it is a teammate, after the ball
//                     travelled at least StatsConfig::min_pass_distance from where it
//                     was in the last tick the passer controlled it (straight-line
//                     distance to where it is in the tick the teammate takes control).
//                     An opponent's control between the two breaks the chain (it starts
//                     a chain of its own); ticks in which nobody controls the ball (in
//                     flight) change nothing; a teammate taking control sooner than that
//                     (two robots side by side) is no pass but carries the chain on from
//                     that teammate. The same robot controlling again is no pass.
//                   - "touch": the ball is touched by one robot, and the next
//                     robot to touch it is a teammate, after the ball travelled at least
//                     StatsConfig::min_pass_distance from where the first robot last
//                     touched it (the ball's position after the step, in the last tick
//                     the first robot touched it, to its position in the tick the
//                     teammate touches it). The same robot touching again is no pass.
//                     Touches by both teams in the same tick break the chain (the next
//                     touch starts a new one). When several robots of one team touch in
//                     the same tick, a teammate of the previous toucher among them
//                     completes the pass, and the chain continues from the
//                     lowest-numbered robot of that tick other than the previous toucher
//                     (or the previous toucher alone).
//                   Under both, any call ends the chain.
//  shots            shots on goal: in the tick a team's touch ends (it touched the ball
//                   in the previous tick and no robot of it touches the ball now), the
//                   ball (after the step) is moving towards the opponents' goal line and,
//                   rolling straight along its velocity with constant deceleration
//                   StatsConfig::rolling_deceleration (walls and robots ignored), its
//                   centre would reach that line before stopping, at |y| strictly less
//                   than goal_width / 2. The shot counts once the ball has then travelled
//                   StatsConfig::shot_confirm_distance untouched and still on such a
//                   path, or when it goes in first; a touch by anyone or any call before
//                   that cancels it. (Without the confirmation a robot dribbling towards
//                   goal, which touches and releases the ball tick after tick, would
//                   "shoot" dozens of times a second.)
//  mode_share       share of ticks in each mode the team reported (e.g. the paper's
//                   tactic), by mode name; every declared name is present (0 when never
//                   reported); unlabelled ticks (kNoLabel) are under "", an undeclared
//                   index i under "#i" (see engine/label_name.h).
//  role_share       share of robot-ticks in each role label, by role name, with the same
//                   naming.
// Every tick observed counts, whatever the game state.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "engine/referee/call.h"
#include "engine/stats_config.h"
#include "engine/team.h"
#include "engine/tick_facts.h"

namespace pitchlab {

// Counts by FoulKind (index 0, kNone, stays 0), and shares (0..1) by label name.
using FoulCounts = std::array<int, static_cast<int>(FoulKind::kCount)>;
using LabelShares = std::map<std::string, double>;

// Each statistic has its row in TeamStatFields() (engine/team_stat_fields.h): the JSON,
// the MPI wire encoding and the metric table iterate that table.
struct TeamStats {
  int goals = 0;
  int own_goals = 0;
  int disallowed_goals = 0;
  FoulCounts fouls{};
  int stalemates = 0;
  double possession = 0.0;
  int passes = 0;
  int shots = 0;
  LabelShares mode_share;
  LabelShares role_share;

  int TotalFouls() const;
  bool operator==(const TeamStats&) const = default;
};

struct MatchStats {
  std::array<TeamStats, kTeams> team;
  std::int64_t ticks = 0;
};

// Accumulates statistics tick by tick. The Match feeds it; tests feed it scripted
// sequences.
class StatsRecorder {
 public:
  // `rolling_deceleration` (m/s^2) is the ball's (BallParams), for shot prediction.
  // Throws std::invalid_argument naming the StatsConfig field when a distance is
  // negative or not finite, or a rule is not one of its enum's values.
  StatsRecorder(const StatsConfig& config, std::array<LabelSet, kTeams> labels,
                double rolling_deceleration = 0.9);
  // One tick: its facts (after the step), the call made (if any), and the commands the
  // teams returned for this tick (for their labels). Throws std::invalid_argument when
  // facts.world or facts.field is null, or when a goal, disallowed-goal, foul or
  // goal-area-stalemate call names no team (Call::team not 0 or 1).
  void Observe(const TickFacts& facts, const std::optional<Call>& call,
               const std::array<TeamCommand, kTeams>& commands);
  // Statistics so far (shares computed over the ticks observed).
  MatchStats Result() const;

 private:
  // The robot in control this tick (Control above): team -1 when nobody.
  struct Controller {
    int team = -1;
    int robot = -1;
  };
  Controller FindController(const WorldState& world) const;
  void ObservePossession(const WorldState& world, const Controller& control,
                         const std::array<std::uint8_t, kTeams>& touch);
  void ObserveControlPasses(const WorldState& world, const Controller& control);
  void ObserveShots(const TickFacts& facts,
                    const std::array<std::uint8_t, kTeams>& touch);
  void ObserveTouchPasses(const TickFacts& facts,
                          const std::array<std::uint8_t, kTeams>& touch);
  void ChargeStalemate(const WorldState& world, const Call& call);
  bool IsShot(const TickFacts& facts, int team) const;
  void ObserveCall(const WorldState& world, const Call& call);

  StatsConfig config_;
  double rolling_deceleration_;
  std::array<LabelSet, kTeams> labels_;
  MatchStats stats_;
  // Possession: ticks counted per team, and the team carried over ("control": the last
  // controller; "last_touch": the last toucher).
  std::array<std::int64_t, kTeams> control_ticks_{0, 0};
  int controlling_team_ = -1;
  // Pass chain (both rules): the passer (last robot to touch / control the ball) and
  // where the ball was when it last touched / controlled it.
  int last_touch_team_ = -1;
  int last_touch_robot_ = -1;
  Vec2 last_touch_pos_;
  std::array<std::uint8_t, kTeams> prev_touch_{0, 0};
  // A shot released but not yet confirmed, per team, and where the ball left the robot.
  std::array<bool, kTeams> shot_pending_{false, false};
  std::array<Vec2, kTeams> shot_release_{};
  // Ticks (robot-ticks for roles) per label index 0..255, kNoLabel included: a flat
  // table, as this runs every tick of every match.
  using LabelCounts = std::array<std::int64_t, 256>;
  std::array<LabelCounts, kTeams> mode_ticks_{};
  std::array<LabelCounts, kTeams> role_ticks_{};
};

}  // namespace pitchlab
