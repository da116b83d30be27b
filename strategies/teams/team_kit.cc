#include "strategies/teams/team_kit.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/tick_facts.h"
#include "strategies/principle/rule_guards.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

// The parameters of principle's table (principle_params.cc) that the teams expose, in
// the order the teams declare them. Their declarations -- type, default, range, unit,
// help -- are principle's own (PrincipleParamTable()), copied by name, so each has one
// home. The kit overrides none of their defaults; what differs per team is only the
// skill defaults (SkillParamTable(skill_defaults)) and the teams' own parameters.
constexpr std::string_view kKitNames[] = {
    "possession_distance", "shot_margin",         "keeper_line", "keeper_reach",
    "keeper_clear_angle",  "defender_clear_cone", "area_margin", "ball_standoff",
    "keeper_keep_off",     "wall_guard",
};

const ParamSpec& PrincipleSpec(std::string_view name) {
  const ParamSpec* spec = PrincipleParamTable().Find(name);
  if (spec == nullptr) {
    throw std::logic_error("team kit: principle declares no parameter '" +
                           std::string(name) + "'");
  }
  return *spec;
}

}  // namespace

ParamTable TeamKitTable(const SkillParams& skill_defaults) {
  ParamTable t;
  for (std::string_view name : kKitNames) t.Add(PrincipleSpec(name));
  t.Double("restart_follow_up", 1.0, 0.0, 5.0, "s",
           "after a restart of ours its kicker keeps going for the ball this long");
  t.Include(SkillParamTable(skill_defaults));
  return t;
}

double ReadRestartFollowUp(const ParamValues& values) {
  return values.GetDouble("restart_follow_up");
}

PrincipleParams ReadTeamKit(const ParamValues& values) {
  // Principle's defaults, with the kit's fields taken from `values`; principle's own
  // reader maps names to fields.
  ParamValues merged = PrincipleParamTable().Defaults(values.owner());
  for (std::string_view name : kKitNames) {
    merged.Set(std::string(name), values.Get(name));
  }
  PrincipleParams p = ReadPrincipleParams(merged);
  p.skills = ReadSkillParams(values);
  return p;
}

void RestartTracker::Reset() { *this = RestartTracker(follow_up_); }

bool RestartTracker::Update(const TeamView& view) {
  const bool begins =
      !started_ || view.tick < last_tick_ ||
      (view.game_state != GameState::kPlay && view.game_state != last_state_);
  const bool ours =
      view.game_state != GameState::kPlay && view.restart_owner != RestartOwner::kThem;
  if (!ours) {
    restart_robot_ = -1;
  } else if (begins || restart_robot_ < 0) {
    if (view.game_state == GameState::kGoalKick) {
      restart_robot_ = 0;
    } else {
      restart_robot_ = 1;
      for (int r = 2; r < kRobotsPerTeam; ++r) {
        if (Distance(view.us[r].pos, view.ball.pos) <
            Distance(view.us[restart_robot_].pos, view.ball.pos)) {
          restart_robot_ = r;
        }
      }
    }
  }
  if (view.game_state != GameState::kPlay) {
    kicker_ = restart_robot_ > 0 ? restart_robot_ : -1;
    follower_ = -1;
  } else {
    if (last_state_ != GameState::kPlay || begins) play_from_ = view.tick;
    const double since = static_cast<double>(view.tick - play_from_) * view.dt;
    follower_ = kicker_ > 0 && since < follow_up_ ? kicker_ : -1;
  }
  started_ = true;
  last_state_ = view.game_state;
  last_tick_ = view.tick;
  return begins;
}

void RestartTracker::Apply(const TeamView& view, Plan& plan,
                           const PrincipleParams& p) const {
  if (view.game_state == GameState::kPlay) {
    if (follower_ > 0) {
      const ShotChoice shot = view.ball.pos.x < 0.0
                                  ? Clearance(view, TheirGoalCentre(view), p)
                                  : GoalShot(view, p);
      plan[follower_] = GoForBall(view, follower_, shot, p);
    }
    return;
  }
  if (restart_robot_ > 0) {
    plan[restart_robot_] = GoForBall(view, restart_robot_, GoalShot(view, p), p);
  }
  if (view.restart_owner == RestartOwner::kThem) {
    for (int r = 1; r < kRobotsPerTeam; ++r) plan[r] = Intent{{}, view.us[r].pos};
  }
}

namespace {

// Beyond principle's guards, which count the robots that want to be in the own
// penalty area: robots that are in it count too. With more field robots inside than
// the league's limit allows (kMaxDefendersInPenaltyArea - 1 besides the goalkeeper),
// those inside other than the ball-goer, highest index first, leave at full speed
// until the limit holds; with the places taken, a robot about to come in (its
// position area_lookahead ahead at its velocity inside) backs off the way it came.
void GuardPenaltyAreaPlaces(const TeamView& view, int ball_goer, Plan& plan,
                            const PrincipleParams& p) {
  const Rect area = PenaltyArea(*view.field, -1);
  constexpr int kPlaces = kMaxDefendersInPenaltyArea - 1;
  int inside = 0;
  for (int r = 1; r < kRobotsPerTeam; ++r)
    inside += RobotInArea(area, view.us[r].pos, view.robot_size);
  const double half = 0.5 * view.robot_size;
  for (int r = kRobotsPerTeam - 1; r >= 1 && inside > kPlaces; --r) {
    if (r == ball_goer || !RobotInArea(area, view.us[r].pos, view.robot_size)) continue;
    const Vec2 out = PushOut(view, area, view.us[r].pos, 2.0 * p.area_margin);
    plan[r].target = out;
    plan[r].goes_for_ball = false;
    plan[r].guarded = true;
    plan[r].wheels = DriveTowards(view, r, out, p.skills.max_speed, p.skills);
    --inside;
  }
  if (inside < kPlaces) return;
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    const Vec2 pos = view.us[r].pos;
    if (r == ball_goer || RobotInArea(area, pos, view.robot_size)) continue;
    const Vec2 ahead =
        ClampToField(*view.field, pos + view.us[r].vel * p.area_lookahead, half);
    if (!RobotInArea(area, ahead, view.robot_size) && !area.Contains(plan[r].target))
      continue;
    const Vec2 back = ClampToField(
        *view.field,
        PushOut(view, area, pos - view.us[r].vel * p.area_lookahead, p.area_margin),
        half);
    plan[r].target = back;
    plan[r].goes_for_ball = false;
    plan[r].guarded = true;
    plan[r].wheels = GoToPointAvoiding(view, r, back, p.skills);
  }
}

}  // namespace

TeamCommand FinishPlan(const TeamView& view, int preferred, Plan& plan,
                       const PrincipleParams& p, std::uint8_t mode,
                       const std::array<std::uint8_t, kRobotsPerTeam>& roles,
                       int* ball_goer) {
  if (plan[0].goes_for_ball) preferred = 0;  // the goalkeeper clears its goal area
  const int goer = GuardBallGoers(view, preferred, plan, p);
  GuardAreas(view, goer, plan, p);
  GuardTheirGoalkeeper(view, plan, p);
  GuardPenaltyAreaPlaces(view, goer, plan, p);
  if (ball_goer != nullptr) *ball_goer = goer;
  TeamCommand cmd;
  cmd.mode = mode;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    WheelCommand w = plan[r].wheels;
    if (p.wall_guard && r > 0) w = WallGuard(view, r, w, p.skills);
    cmd.wheels[r] = ClampWheels(w, view.max_wheel_speed);
    cmd.roles[r] = roles[r];
  }
  return cmd;
}

Intent MoveTo(const TeamView& view, int robot, Vec2 target, const PrincipleParams& p,
              bool face_ball) {
  Intent intent;
  intent.target = target;
  if (face_ball && AtPoint(view, robot, target, p.skills)) {
    const Vec2 to_ball = view.ball.pos - view.us[robot].pos;
    intent.wheels =
        TurnToHeading(view, robot, std::atan2(to_ball.y, to_ball.x), p.skills);
  } else {
    intent.wheels = GoToPointAvoiding(view, robot, target, p.skills);
  }
  return intent;
}

Vec2 OutsideOwnPenaltyArea(const TeamView& view, Vec2 target, const PrincipleParams& p) {
  return PushOut(view, PenaltyArea(*view.field, -1), target, p.area_margin);
}

int NearestRobot(const TeamView& view, const std::array<int, 2>& candidates, Vec2 point,
                 int current, double margin) {
  int best = -1;
  for (int r : candidates) {
    if (r < 0) continue;
    if (best < 0 || Distance(view.us[r].pos, point) < Distance(view.us[best].pos, point))
      best = r;
  }
  for (int r : candidates) {
    if (r == current && r >= 0 &&
        Distance(view.us[r].pos, point) <= Distance(view.us[best].pos, point) + margin) {
      return r;
    }
  }
  return best;
}

int SideOf(double y, int current, double hysteresis) {
  if (current == 0) return y >= 0.0 ? 1 : -1;
  if (current > 0 && y < -hysteresis) return -1;
  if (current < 0 && y > hysteresis) return 1;
  return current;
}

}  // namespace pitchlab
