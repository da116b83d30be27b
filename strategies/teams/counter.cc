#include "strategies/teams/counter.h"

#include <algorithm>
#include <cmath>

#include "strategies/core/registry.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

constexpr std::array<int, 2> kBlockers{1, 2};
constexpr std::array<int, 2> kForwards{3, 4};

SkillParams CounterSkillDefaults() {
  SkillParams s;
  s.max_speed = 3.0;  // fast: the engine clamps to the robots' own limit
  return s;
}

}  // namespace

const ParamTable& CounterParamTable() {
  static const ParamTable table = [] {
    const CounterParams d;
    ParamTable t;
    t.Double("press_line", d.press_line, -0.6, 0.6, "m",
             "x the ball must be behind for the blockers to press (else the forwards)")
        .Double("press_hysteresis", d.press_hysteresis, 0.0, 0.3, "m",
                "the ball must pass press_line by this much to switch block/break")
        .Double("block_line", d.block_line, 0.25, 0.9, "m",
                "the blockers' deep line: distance from the own goal line")
        .Double("block_reach", d.block_reach, 0.1, 0.8, "m",
                "farthest |y| of a blocker on its line")
        .Double(
            "screen_distance", d.screen_distance, 0.25, 0.8, "m",
            "the screening blocker's distance from the own goal centre towards the ball")
        .Double("forward_x", d.forward_x, 0.0, 0.95, "m",
                "the forwards' waiting line in the opponent half (team-frame x)")
        .Double("forward_y", d.forward_y, 0.0, 0.8, "m",
                "the forwards' |y| while waiting")
        .Double("forward_shift", d.forward_shift, 0.0, 1.0, "",
                "the waiting forwards' y follows the ball's by this fraction")
        .Double("lead", d.lead, 0.0, 0.6, "m",
                "the long kick aims this far ahead (+x) of the open forward")
        .Double("support_offset", d.support_offset, -0.3, 0.6, "m",
                "break: the running forward stays this far behind the ball along x")
        .Double("support_y", d.support_y, 0.0, 0.8, "m",
                "break: the running forward's distance across from the ball")
        .Double("switch_margin", d.switch_margin, 0.0, 0.4, "m",
                "another robot must be nearer the ball by this to take it over")
        .Include(TeamKitTable(CounterSkillDefaults()));
    return t;
  }();
  return table;
}

CounterParams ReadCounterParams(const ParamValues& v) {
  CounterParams p;
  p.press_line = v.GetDouble("press_line");
  p.press_hysteresis = v.GetDouble("press_hysteresis");
  p.block_line = v.GetDouble("block_line");
  p.block_reach = v.GetDouble("block_reach");
  p.screen_distance = v.GetDouble("screen_distance");
  p.forward_x = v.GetDouble("forward_x");
  p.forward_y = v.GetDouble("forward_y");
  p.forward_shift = v.GetDouble("forward_shift");
  p.lead = v.GetDouble("lead");
  p.support_offset = v.GetDouble("support_offset");
  p.support_y = v.GetDouble("support_y");
  p.switch_margin = v.GetDouble("switch_margin");
  p.kit = ReadTeamKit(v);
  return p;
}

Counter::Counter(const ParamValues& values)
    : Strategy(values),
      p_(ReadCounterParams(values)),
      restart_(ReadRestartFollowUp(values)) {
  Reset(0);
}

void Counter::Reset(std::uint64_t /*seed*/) {
  restart_.Reset();
  mode_ = kBlock;
  mode_set_ = false;
  winner_ = striker_ = -1;
  runner_side_ = 0;
  roles_ = {};
  plan_ = {};
  ball_goer_ = -1;
}

LabelSet Counter::Labels() const {
  return {{"block", "break"},
          {"goalkeeper", "winner", "screen", "striker", "runner", "waiting"}};
}

Vec2 Counter::CounterTarget(const TeamView& view) const {
  auto openness = [&](int r) {
    double nearest = 1e9;
    for (const BodyState& o : view.them)
      nearest = std::min(nearest, Distance(o.pos, view.us[r].pos));
    return nearest;
  };
  const int open =
      openness(kForwards[1]) > openness(kForwards[0]) ? kForwards[1] : kForwards[0];
  return ClampToField(*view.field, view.us[open].pos + Vec2{p_.lead, 0.0},
                      0.5 * view.robot_size);
}

TeamCommand Counter::Decide(const TeamView& view) {
  const PrincipleParams& kit = p_.kit;
  const bool restart = restart_.Update(view);
  const double bx = view.ball.pos.x;
  if (restart || !mode_set_) {
    mode_ = bx < p_.press_line ? kBlock : kBreak;
    winner_ = striker_ = -1;
  } else if (mode_ == kBlock && bx > p_.press_line + p_.press_hysteresis) {
    mode_ = kBreak;
  } else if (mode_ == kBreak && bx < p_.press_line - p_.press_hysteresis) {
    mode_ = kBlock;
  }
  mode_set_ = true;

  const double goal_line = -view.field->HalfLength();
  const Vec2 ball = view.ball.pos;
  plan_[0] = GoalkeeperIntent(view, kit);
  roles_[0] = kGoalkeeper;
  int preferred = -1;
  if (mode_ == kBlock) {
    striker_ = -1;
    winner_ = NearestRobot(view, kBlockers, ball, winner_, p_.switch_margin);
    const int screen = winner_ == kBlockers[0] ? kBlockers[1] : kBlockers[0];
    plan_[winner_] =
        GoForBall(view, winner_, Clearance(view, CounterTarget(view), kit), kit);
    roles_[winner_] = kWinner;
    const Vec2 goal = OwnGoalCentre(view);
    Vec2 dir = (ball - goal).Normalized();
    if (dir == Vec2{}) dir = {1.0, 0.0};
    const double reach = std::min(p_.screen_distance, 0.5 * Distance(ball, goal));
    const Vec2 screen_at = ClampToField(*view.field, goal + dir * std::max(reach, 0.0),
                                        0.5 * view.robot_size);
    plan_[screen] = MoveTo(view, screen, screen_at, kit);
    roles_[screen] = kScreen;
    preferred = winner_;
    for (int k = 0; k < 2; ++k) {
      const int r = kForwards[k];
      const double side = k == 0 ? 1.0 : -1.0;
      const double y =
          std::clamp(side * p_.forward_y + p_.forward_shift * ball.y,
                     -view.field->HalfWidth() + 0.1, view.field->HalfWidth() - 0.1);
      plan_[r] = MoveTo(view, r, {p_.forward_x, y}, kit, /*face_ball=*/true);
      roles_[r] = kWaiting;
    }
  } else {
    winner_ = -1;
    striker_ = NearestRobot(view, kForwards, ball, striker_, p_.switch_margin);
    const int runner = striker_ == kForwards[0] ? kForwards[1] : kForwards[0];
    plan_[striker_] = GoForBall(view, striker_, GoalShot(view, kit), kit);
    roles_[striker_] = kStriker;
    runner_side_ = SideOf(-ball.y, runner_side_, 0.1);
    const double hx = view.field->HalfLength() - 0.15;
    const Vec2 run{
        std::clamp(ball.x - p_.support_offset, 0.0, hx),
        std::clamp(ball.y + runner_side_ * p_.support_y, -view.field->HalfWidth() + 0.1,
                   view.field->HalfWidth() - 0.1)};
    plan_[runner] = MoveTo(view, runner, run, kit);
    roles_[runner] = kRunner;
    preferred = striker_;
    for (int k = 0; k < 2; ++k) {
      const int r = kBlockers[k];
      const double offset = k == 0 ? 0.08 : -0.08;  // side by side, not stacked
      Intent in;
      in.target = HoldLineTarget(view, goal_line + p_.block_line, -p_.block_reach,
                                 p_.block_reach, kit.skills, offset);
      in.wheels = HoldLine(view, r, goal_line + p_.block_line, -p_.block_reach,
                           p_.block_reach, kit.skills, offset);
      plan_[r] = in;
      roles_[r] = kScreen;
    }
  }
  restart_.Apply(view, plan_, kit);
  if (restart_.restart_robot() >= 0) preferred = restart_.restart_robot();
  return FinishPlan(view, preferred, plan_, kit, mode_, roles_, &ball_goer_);
}

PITCHLAB_REGISTER_STRATEGY(
    Counter, "counter",
    "fast counter-attack: a low block of keeper and two blockers wins the ball and "
    "kicks it long to two forwards who stay high",
    CounterParamTable());

}  // namespace pitchlab
