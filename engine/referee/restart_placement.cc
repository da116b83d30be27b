// Restart placements. Positions are written in a team's frame where useful: u along
// the team's attack direction (u < 0 is its own half), v = world y. Every spot is a
// fraction of the field's dimensions or a clearance from another body, so other field
// presets get sensible placements too; tests/engine/referee/restart_placement_test.cc
// checks both presets (inside the field, no overlaps, no area fouls).
#include "engine/referee/restart_placement.h"

#include <stdexcept>
#include <string>

#include "engine/referee/rule_util.h"

namespace pitchlab {

namespace {

// Gap left between bodies placed next to each other (m).
constexpr double kClearance = 0.02;
// Free ball: the two contesting robots stand this far from the ball along x
// (engine/referee/RULES.md, Free ball).
constexpr double kFreeBallRobotDistance = 0.25;
// Kick-off: the deeper line of field robots stands this far behind the first (m).
constexpr double kKickOffLineSpacing = 0.2;

class Placer {
 public:
  Placer(const MatchConfig& config, WorldState& world)
      : config_(config), world_(world), field_(config.field) {}

  // Robot `r` of `team` at world position `pos`, facing the opponents' goal, at rest.
  void Robot(int team, int r, Vec2 pos) {
    BodyState& body = world_.robots[team][r];
    body.pos = pos;
    body.heading = AttackSign(team, world_.half) > 0 ? 0.0 : kPi;
    body.vel = {};
    body.angular_vel = 0.0;
  }
  // Same, with the position in `team`'s frame (u towards the opponents' goal).
  void RobotInTeamFrame(int team, int r, double u, double v) {
    Robot(team, r, {AttackSign(team, world_.half) * u, v});
  }
  void Ball(Vec2 pos) {
    world_.ball.pos = pos;
    world_.ball.vel = {};
  }
  // The goalkeeper's usual spot: in its goal area, one robot size off the goal line.
  void Goalkeeper(int team, double v = 0.0) {
    RobotInTeamFrame(team, 0, -(field_.HalfLength() - RobotSize()), v);
  }

  double RobotSize() const { return config_.robot.size; }
  double RobotHalf() const { return 0.5 * config_.robot.size; }
  double BallRadius() const { return config_.ball.radius; }
  const FieldGeometry& field() const { return field_; }
  int half() const { return world_.half; }

 private:
  const MatchConfig& config_;
  WorldState& world_;
  const FieldGeometry& field_;
};

// Ball at the centre. Kicking team: goalkeeper, robot 1 right behind the ball inside
// the centre circle, robots 2-3 on a line just outside the circle, robot 4 deeper.
// Other team: goalkeeper and robots 1-4 on the same two lines, all outside the circle.
void KickOff(Placer& p, int kicker) {
  const FieldGeometry& f = p.field();
  const double line_a = -(f.centre_circle_radius + p.RobotSize() + kClearance);
  const double line_b = line_a - kKickOffLineSpacing;
  const double wing = 0.5 * f.HalfWidth();
  p.Ball({0.0, 0.0});
  for (int team : {kicker, Opponent(kicker)}) {
    p.Goalkeeper(team);
    if (team == kicker) {
      p.RobotInTeamFrame(team, 1, -(p.BallRadius() + p.RobotHalf() + kClearance), 0.0);
    } else {
      p.RobotInTeamFrame(team, 1, line_a, 0.0);
    }
    p.RobotInTeamFrame(team, 2, line_a, wing);
    p.RobotInTeamFrame(team, 3, line_a, -wing);
    p.RobotInTeamFrame(team, 4, line_b, 0.0);
  }
}

// Ball on the offender's penalty spot; the offender's goalkeeper with its back on its
// goal line; the kicker (robot 1) behind the ball; everyone else in the other half:
// the offender's robots 1-4 just past the halfway line, the kicker's robots 2-4 deeper
// (outside their own penalty area), the kicker's goalkeeper in front of its goal.
void PenaltyKick(Placer& p, int kicker) {
  const FieldGeometry& f = p.field();
  const int offender = Opponent(kicker);
  const int goal = OwnGoalSign(offender, p.half());  // the goal under attack
  const int far = -goal;                             // x sign of the other half
  const Vec2 spot = PenaltySpot(f, goal);
  p.Ball(spot);
  p.Robot(offender, 0, {goal * (f.HalfLength() - p.RobotHalf()), 0.0});
  p.Robot(kicker, 1,
          {spot.x - goal * (p.BallRadius() + p.RobotHalf() + kClearance), 0.0});
  p.Goalkeeper(kicker);
  const double near_line = 2.0 * p.RobotSize();
  const double deep_line = near_line + 2.5 * p.RobotSize();
  const double hw = f.HalfWidth();
  const double offender_v[4] = {0.6 * hw, 0.2 * hw, -0.2 * hw, -0.6 * hw};
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    p.Robot(offender, r, {far * near_line, offender_v[r - 1]});
  }
  const double kicker_v[3] = {0.5 * hw, 0.0, -0.5 * hw};
  for (int r = 2; r < kRobotsPerTeam; ++r) {
    p.Robot(kicker, r, {far * deep_line, kicker_v[r - 2]});
  }
}

// Ball in the defending team's goal area, its goalkeeper between the ball and the goal
// line; its robots 1-4 on a line just outside its penalty area; the other team's
// robots 1-4 just past the halfway line in the defending half, its goalkeeper at home.
void GoalKick(Placer& p, int defender) {
  const FieldGeometry& f = p.field();
  const int attacker = Opponent(defender);
  const int goal = OwnGoalSign(defender, p.half());
  const double keeper_depth = p.RobotHalf() + 0.25 * kClearance;  // from the line
  const double ball_depth =
      keeper_depth + p.RobotHalf() + p.BallRadius() + 0.5 * kClearance;
  p.Robot(defender, 0, {goal * (f.HalfLength() - keeper_depth), 0.0});
  p.Ball({goal * (f.HalfLength() - ball_depth), 0.0});
  const double hw = f.HalfWidth();
  const double defender_u = -(f.HalfLength() - f.penalty_area_depth - p.RobotSize());
  const double defender_v[4] = {0.75 * hw, 0.25 * hw, -0.25 * hw, -0.75 * hw};
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    p.RobotInTeamFrame(defender, r, defender_u, defender_v[r - 1]);
  }
  p.Goalkeeper(attacker);
  const double attacker_v[4] = {0.6 * hw, 0.2 * hw, -0.2 * hw, -0.6 * hw};
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    p.RobotInTeamFrame(attacker, r, 2.0 * p.RobotSize(), attacker_v[r - 1]);
  }
}

// Ball on the free-ball spot of the quarter holding `where`; each team's robot 1 at
// kFreeBallRobotDistance from it along x on its own goal's side; goalkeepers in front
// of their goals, nudged into the other half across (y); robots 2-4 of each team in
// its own half, across in the other y half, so out of the ball's quarter.
void FreeBall(Placer& p, Vec2 where) {
  const FieldGeometry& f = p.field();
  const Vec2 spot = FreeBallSpot(f, where);
  const double other_y = spot.y < 0.0 ? 1.0 : -1.0;  // sign of y away from the quarter
  const double hl = f.HalfLength(), hw = f.HalfWidth();
  p.Ball(spot);
  for (int team = 0; team < kTeams; ++team) {
    const int attack = AttackSign(team, p.half());
    p.Robot(team, 1, {spot.x - attack * kFreeBallRobotDistance, spot.y});
    p.Goalkeeper(team, other_y * p.RobotSize());
    p.RobotInTeamFrame(team, 2, -0.2 * hl, other_y * 0.3 * hw);
    p.RobotInTeamFrame(team, 3, -0.2 * hl, other_y * 0.7 * hw);
    p.RobotInTeamFrame(team, 4, -0.5 * hl, other_y * 0.5 * hw);
  }
}

int RequireTeam(const Call& call) {
  if (call.restart_team != kHome && call.restart_team != kAway) {
    throw std::invalid_argument(
        std::string("PlaceForRestart: call.restart_team must be ") + "0 or 1 for a " +
        RestartKindName(call.restart) + " restart, got " +
        std::to_string(call.restart_team));
  }
  return call.restart_team;
}

}  // namespace

void PlaceForRestart(const Call& call, const MatchConfig& config, WorldState& world) {
  Placer p(config, world);
  switch (call.restart) {
    case RestartKind::kNone:
      return;
    case RestartKind::kKickOff:
      KickOff(p, RequireTeam(call));
      return;
    case RestartKind::kPenaltyKick:
      PenaltyKick(p, RequireTeam(call));
      return;
    case RestartKind::kGoalKick:
      GoalKick(p, RequireTeam(call));
      return;
    case RestartKind::kFreeBall:
      FreeBall(p, call.spot);
      return;
  }
  throw std::invalid_argument("PlaceForRestart: unknown call.restart value " +
                              std::to_string(static_cast<int>(call.restart)));
}

}  // namespace pitchlab
