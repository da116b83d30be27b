#include "strategies/teams/zone.h"

#include <algorithm>
#include <cmath>

#include "strategies/core/registry.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

// The lanes' sides (sign of y): robot 1 left, 2 centre, 3 right.
constexpr int kLaneSide[kRobotsPerTeam] = {0, 1, 0, -1, 0};

SkillParams ZoneSkillDefaults() {
  SkillParams s;
  s.max_speed = 3.0;
  return s;
}

}  // namespace

const ParamTable& ZoneParamTable() {
  static const ParamTable table = [] {
    const ZoneParams d;
    ParamTable t;
    t.Double("lane_split", d.lane_split, 0.05, 0.8, "m",
             "|y| of the borders between the left, centre and right lanes")
        .Double("lane_y", d.lane_y, 0.1, 0.85, "m", "|y| of the side lanes' home spots")
        .Double("zone_hysteresis", d.zone_hysteresis, 0.0, 0.3, "m",
                "the ball must pass a zone border by this to change the pressing robot")
        .Double("zone_depth", d.zone_depth, -0.3, 0.8, "m",
                "lane players' home spots stay this far behind the ball along x")
        .Double("zone_min_x", d.zone_min_x, -0.8, 0.5, "m",
                "lane players' home spots: smallest x (team frame)")
        .Double("zone_max_x", d.zone_max_x, -0.3, 1.0, "m",
                "lane players' home spots: largest x (team frame)")
        .Double("centre_lag", d.centre_lag, -0.3, 0.6, "m",
                "the centre lane's home spot lags further behind the ball by this")
        .Double("sweeper_zone", d.sweeper_zone, 0.3, 1.1, "m",
                "the sweeper's zone: x below this distance from the own goal line")
        .Double("sweeper_line", d.sweeper_line, 0.2, 0.9, "m",
                "the sweeper's line: distance from the own goal line")
        .Double("sweeper_reach", d.sweeper_reach, 0.1, 0.8, "m",
                "farthest |y| of the sweeper on its line")
        .Double(
            "sweeper_step", d.sweeper_step, 0.0, 1.0, "",
            "the sweeper's line steps up with the ball by this fraction of its advance")
        .Include(TeamKitTable(ZoneSkillDefaults()));
    return t;
  }();
  return table;
}

ZoneParams ReadZoneParams(const ParamValues& v) {
  ZoneParams p;
  p.lane_split = v.GetDouble("lane_split");
  p.lane_y = v.GetDouble("lane_y");
  p.zone_hysteresis = v.GetDouble("zone_hysteresis");
  p.zone_depth = v.GetDouble("zone_depth");
  p.zone_min_x = v.GetDouble("zone_min_x");
  p.zone_max_x = v.GetDouble("zone_max_x");
  p.centre_lag = v.GetDouble("centre_lag");
  p.sweeper_zone = v.GetDouble("sweeper_zone");
  p.sweeper_line = v.GetDouble("sweeper_line");
  p.sweeper_reach = v.GetDouble("sweeper_reach");
  p.sweeper_step = v.GetDouble("sweeper_step");
  p.kit = ReadTeamKit(v);
  return p;
}

Zone::Zone(const ParamValues& values)
    : Strategy(values),
      p_(ReadZoneParams(values)),
      restart_(ReadRestartFollowUp(values)) {
  Reset(0);
}

void Zone::Reset(std::uint64_t /*seed*/) {
  restart_.Reset();
  owner_ = 0;
  roles_ = {};
  plan_ = {};
  ball_goer_ = -1;
}

LabelSet Zone::Labels() const {
  return {{"left", "centre", "right", "sweeper"},
          {"goalkeeper", "pressing", "holding", "sweeper"}};
}

int Zone::ZoneOwner(const TeamView& view, Vec2 ball, int current) const {
  const double h = p_.zone_hysteresis;
  const double sweep_x = -view.field->HalfLength() + p_.sweeper_zone;
  // The current owner keeps the ball until it is clearly out of its zone.
  auto in_zone = [&](int r, double grow) {
    if (r == kSweeperRobot) return ball.x < sweep_x + grow;
    if (ball.x < sweep_x - grow) return false;
    if (kLaneSide[r] > 0) return ball.y > p_.lane_split - grow;
    if (kLaneSide[r] < 0) return ball.y < -p_.lane_split + grow;
    return std::abs(ball.y) < p_.lane_split + grow;
  };
  if (current > 0 && in_zone(current, h)) return current;
  for (int r : {4, 1, 2, 3}) {
    if (in_zone(r, 0.0)) return r;
  }
  // Reached when no zone holds the ball: the lanes' tests are strict, so with |y|
  // exactly lane_split (outside the sweeper's zone) none matches; the centre lane
  // takes it.
  return 2;
}

Vec2 Zone::HomeSpot(const TeamView& view, int robot) const {
  const double lo = std::min(p_.zone_min_x, p_.zone_max_x);
  const double hi = std::max(p_.zone_min_x, p_.zone_max_x);
  const double lag = p_.zone_depth + (kLaneSide[robot] == 0 ? p_.centre_lag : 0.0);
  const double x = std::clamp(view.ball.pos.x - lag, lo, hi);
  // The centre lane leans to the ball's side, inside its lane.
  const double y =
      kLaneSide[robot] != 0
          ? kLaneSide[robot] * p_.lane_y
          : std::clamp(view.ball.pos.y, -0.5 * p_.lane_split, 0.5 * p_.lane_split);
  return {x, y};
}

double Zone::SweeperLineX(const TeamView& view) const {
  const double goal_line = -view.field->HalfLength();
  const double base = goal_line + p_.sweeper_line;
  const double advance = std::max(0.0, view.ball.pos.x - base);
  // Never in front of its own zone's edge.
  return std::min(base + p_.sweeper_step * advance, goal_line + p_.sweeper_zone - 0.05);
}

TeamCommand Zone::Decide(const TeamView& view) {
  const PrincipleParams& kit = p_.kit;
  const bool restart = restart_.Update(view);
  owner_ = ZoneOwner(view, view.ball.pos, restart ? 0 : owner_);

  plan_[0] = GoalkeeperIntent(view, kit);
  roles_[0] = kGoalkeeper;
  for (int r = 1; r <= 3; ++r) {
    plan_[r] = MoveTo(view, r, OutsideOwnPenaltyArea(view, HomeSpot(view, r), kit), kit,
                      /*face_ball=*/true);
    roles_[r] = kHolding;
  }
  {
    const double x = SweeperLineX(view);
    Intent in;
    in.target = HoldLineTarget(view, x, -p_.sweeper_reach, p_.sweeper_reach, kit.skills);
    in.wheels =
        HoldLine(view, kSweeperRobot, x, -p_.sweeper_reach, p_.sweeper_reach, kit.skills);
    plan_[kSweeperRobot] = in;
    roles_[kSweeperRobot] = kSweeper;
  }
  // The owner presses: a clearance forward in the home half, a shot in theirs.
  const Vec2 ball = view.ball.pos;
  const ShotChoice shot =
      ball.x < 0.0 ? Clearance(view, TheirGoalCentre(view), kit) : GoalShot(view, kit);
  plan_[owner_] = GoForBall(view, owner_, shot, kit);
  roles_[owner_] = kPressing;

  restart_.Apply(view, plan_, kit);
  const int preferred = restart_.restart_robot() >= 0 ? restart_.restart_robot() : owner_;
  const std::uint8_t mode =
      owner_ == kSweeperRobot ? 3 : static_cast<std::uint8_t>(owner_ - 1);
  return FinishPlan(view, preferred, plan_, kit, mode, roles_, &ball_goer_);
}

PITCHLAB_REGISTER_STRATEGY(
    Zone, "zone",
    "zone defence with a sweeper: three lane players each press the ball only in "
    "their lane; a sweeper covers behind the line",
    ZoneParamTable());

}  // namespace pitchlab
