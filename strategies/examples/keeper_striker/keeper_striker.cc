// keeper_striker: a small team written against pitchlab's SDK and built outside it
// (CMakeLists.txt beside this file). Plays as `plugin(lib=keeper_striker.so, ...)`.
//
// Frame and units are the view's (engine/team.h): metres, radians, seconds; the field
// centre is the origin and we attack +x, our goal at x = -length/2.
//   robot 0  keeper    on a line `keeper_line` in front of our goal line, at the y the
//                      ball is heading for, within the goal mouth
//   robot 1  striker   goes to a point `approach` behind the ball on the line from the
//                      opponents' goal, then drives through the ball
//   robot 2  striker   the same, from further behind, when the ball is in their half;
//                      a defender otherwise
//   robots 3, 4  defenders  between the ball and our goal, `defend_depth` from it,
//                      outside our penalty area (fouls: two of us in the goal area,
//                      four in the penalty area); no striker enters our goal area
// Mode: "defend" while the ball is in our half, else "attack".
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "strategies/foreign/plugin/plugin_sdk.h"

namespace {

using pitchlab::LabelSet;
using pitchlab::ParamTable;
using pitchlab::ParamValues;
using pitchlab::TeamCommand;
using pitchlab::TeamView;
using pitchlab::Vec2;

const ParamTable& KeeperStrikerParams() {
  static const ParamTable table =
      ParamTable()
          .Double("speed", 1.6, 0.3, 2.9, "m/s", "cruise speed of the field robots")
          .Double("approach", 0.12, 0.03, 0.4, "m",
                  "how far behind the ball a striker lines up")
          .Double("keeper_line", 0.05, 0.0, 0.14, "m",
                  "the keeper's line, from our goal line")
          .Double("defend_depth", 0.45, 0.2, 0.9, "m",
                  "defenders' distance from our goal")
          .Double("turn_gain", 6.0, 1.0, 20.0, "1/s",
                  "turn rate per radian of heading error")
          .Log();
  return table;
}

enum Role : std::uint8_t { kKeeper, kDefender, kStriker };
enum Mode : std::uint8_t { kDefend, kAttack };

constexpr double kPi = std::numbers::pi;

double Wrap(double a) { return std::remainder(a, 2.0 * kPi); }

class KeeperStriker : public pitchlab::Strategy {
 public:
  explicit KeeperStriker(const ParamValues& p)
      : Strategy(p),
        speed_(p.GetDouble("speed")),
        approach_(p.GetDouble("approach")),
        keeper_line_(p.GetDouble("keeper_line")),
        defend_depth_(p.GetDouble("defend_depth")),
        turn_gain_(p.GetDouble("turn_gain")) {}

  void Reset(std::uint64_t /*seed*/) override {}  // deterministic: nothing to seed

  LabelSet Labels() const override {
    return {{"defend", "attack"}, {"keeper", "defender", "striker"}};
  }

  TeamCommand Decide(const TeamView& v) override {
    TeamCommand c;
    const double half = v.field->HalfLength();
    const Vec2 ball = v.ball.pos;
    const bool attack = ball.x > 0.0;
    c.mode = attack ? kAttack : kDefend;
    // Keeper: where the ball is heading, clamped to the goal mouth.
    const double t = v.ball.vel.x < -0.05 ? (ball.x + half) / -v.ball.vel.x : 0.0;
    const double y = std::clamp(ball.y + v.ball.vel.y * std::min(t, 1.0),
                                -v.field->HalfGoalWidth(), v.field->HalfGoalWidth());
    Drive(v, 0, {-half + keeper_line_ + v.robot_size / 2, y}, speed_, &c);
    c.roles[0] = kKeeper;
    Strike(v, 1, approach_, &c);
    if (attack) {
      Strike(v, 2, 2.5 * approach_ + 0.1, &c);
    } else {
      Defend(v, 2, 0.0, &c);
    }
    Defend(v, 3, 0.12, &c);
    Defend(v, 4, -0.12, &c);
    return c;
  }

 private:
  // Towards `target`, forwards or backwards whichever faces it better.
  void Drive(const TeamView& v, int i, Vec2 target, double speed, TeamCommand* c) const {
    const pitchlab::BodyState& b = v.us[i];
    const Vec2 d = target - b.pos;
    const double dist = d.Norm();
    double err = Wrap(std::atan2(d.y, d.x) - b.heading);
    double dir = 1.0;
    if (std::abs(err) > kPi / 2) {  // backing up is quicker than turning round
      err = Wrap(err + kPi);
      dir = -1.0;
    }
    const double forward =
        dir * std::min(speed, 4.0 * dist) * std::max(0.0, std::cos(err));
    const double turn = turn_gain_ * err * v.wheel_track / 2;
    double l = forward - turn, r = forward + turn;
    const double over =
        std::max({std::abs(l), std::abs(r), v.max_wheel_speed}) / v.max_wheel_speed;
    c->wheels[i] = {l / over, r / over};
  }

  void Strike(const TeamView& v, int i, double behind, TeamCommand* c) const {
    const Vec2 goal{v.field->HalfLength(), 0.0};
    const Vec2 to_goal = (goal - v.ball.pos).Normalized();
    const Vec2 rel = v.us[i].pos - v.ball.pos;
    const double along = rel.x * to_goal.x + rel.y * to_goal.y;  // > 0: goal side of it
    const double across = -rel.x * to_goal.y + rel.y * to_goal.x;
    Vec2 spot = v.ball.pos - to_goal * behind;
    if (along > -0.02) {  // on the wrong side: go round the ball, not through it
      const double side = across >= 0 ? 1.0 : -1.0;
      spot = spot + Vec2{-to_goal.y, to_goal.x} * (side * (behind + 0.08));
    }
    const bool lined_up = pitchlab::Distance(v.us[i].pos, spot) < 0.6 * behind + 0.03;
    Drive(v, i, OutsideOwnGoalArea(v, lined_up ? v.ball.pos + to_goal * 0.1 : spot),
          speed_, c);
    c->roles[i] = kStriker;
  }

  // Our goal area is the keeper's: a second robot in it is a foul (a penalty kick).
  static Vec2 OutsideOwnGoalArea(const TeamView& v, Vec2 p) {
    const double edge = -v.field->HalfLength() + v.field->goal_area_depth + v.robot_size;
    if (p.x < edge && std::abs(p.y) < v.field->goal_area_width / 2 + v.robot_size)
      p.x = edge;
    return p;
  }

  // Between the ball and our goal, outside our penalty area (more than three of us in
  // it is a foul), `dy` to the side.
  void Defend(const TeamView& v, int i, double dy, TeamCommand* c) const {
    const double half = v.field->HalfLength();
    const Vec2 own{-half, 0.0};
    const Vec2 spot = own + (v.ball.pos - own).Normalized() * defend_depth_;
    const double min_x = -half + v.field->penalty_area_depth + v.robot_size;
    Drive(v, i, {std::max(spot.x, min_x), spot.y + dy}, speed_, c);
    c->roles[i] = kDefender;
  }

  double speed_, approach_, keeper_line_, defend_depth_, turn_gain_;
};

}  // namespace

PITCHLAB_EXPORT_TEAM(
    KeeperStriker,
    "keeper_striker: a keeper, strikers that line up "
    "behind the ball, defenders outside the penalty area (strategies/examples)",
    KeeperStrikerParams())
