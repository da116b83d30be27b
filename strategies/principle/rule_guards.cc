#include "strategies/principle/rule_guards.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/tick_facts.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

bool StrictlyInside(const Rect& r, Vec2 p) {
  return p.x > r.min_x && p.x < r.max_x && p.y > r.min_y && p.y < r.max_y;
}

void Redirect(const TeamView& view, int robot, Vec2 target, Intent& intent,
              const PrincipleParams& p) {
  intent.target = target;
  intent.wheels = GoToPointAvoiding(view, robot, target, p.skills);
  intent.goes_for_ball = false;
  intent.guarded = true;
}

// Field robots that want to be in `area` (their target strictly inside it grown by
// area_margin), ball-goer first, then those already in it, then by index; the ones past
// `places` are held at the grown area's edge.
void LimitArea(const TeamView& view, const Rect& area, int places, int ball_goer,
               Plan& plan, const PrincipleParams& p) {
  const Rect grown = Grow(area, p.area_margin);
  std::vector<int> wanting;
  auto wants = [&](int r) { return StrictlyInside(grown, plan[r].target); };
  if (ball_goer > 0 && wants(ball_goer)) wanting.push_back(ball_goer);
  for (int pass = 0; pass < 2; ++pass) {  // first those inside, then the others
    for (int r = 1; r < kRobotsPerTeam; ++r) {
      if (r == ball_goer || !wants(r)) continue;
      const bool inside = RobotInArea(area, view.us[r].pos, view.robot_size);
      if (inside == (pass == 0)) wanting.push_back(r);
    }
  }
  for (std::size_t k = 0; k < wanting.size(); ++k) {
    if (static_cast<int>(k) < places) continue;
    const int r = wanting[k];
    Redirect(view, r, PushOut(view, area, plan[r].target, p.area_margin), plan[r], p);
  }
}

}  // namespace

Rect Grow(const Rect& r, double margin) {
  return {r.min_x - margin, r.min_y - margin, r.max_x + margin, r.max_y + margin};
}

Vec2 PushOut(const TeamView& view, const Rect& area, Vec2 p, double margin) {
  const Rect g = Grow(area, margin);
  if (!StrictlyInside(g, p)) return p;
  const double half = 0.5 * view.robot_size;
  const double hx = view.field->HalfLength() - half;
  const double hy = view.field->HalfWidth() - half;
  const Vec2 candidates[] = {
      {g.min_x, p.y}, {g.max_x, p.y}, {p.x, g.min_y}, {p.x, g.max_y}};
  const Vec2* best = nullptr;
  for (const Vec2& c : candidates) {
    if (std::abs(c.x) > hx || std::abs(c.y) > hy) continue;  // beyond a wall or goal line
    if (best == nullptr || Distance(c, p) < Distance(*best, p)) best = &c;
  }
  if (best != nullptr) return *best;
  // The area spans the field: the nearest side, clamped into the field.
  return ClampToField(*view.field,
                      Distance(candidates[1], p) < Distance(candidates[0], p)
                          ? candidates[1]
                          : candidates[0],
                      half);
}

bool SegmentCrosses(const Rect& area, Vec2 a, Vec2 b) {
  // Liang-Barsky clipping of a + t (b - a), t in [0, 1], against the rectangle.
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double pk[4] = {-d.x, d.x, -d.y, d.y};
  const double qk[4] = {a.x - area.min_x, area.max_x - a.x, a.y - area.min_y,
                        area.max_y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (pk[k] == 0.0) {
      if (qk[k] < 0.0) return false;  // parallel and outside
      continue;
    }
    const double t = qk[k] / pk[k];
    if (pk[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

Vec2 DetourCorner(const TeamView& view, const Rect& area, Vec2 from, Vec2 to) {
  const Vec2 centre{0.5 * (area.min_x + area.max_x), 0.5 * (area.min_y + area.max_y)};
  // The field side of an area at a goal line is the one nearer the halfway line.
  const bool field_side_max = centre.x < 0.0;
  const double fx = field_side_max ? area.max_x : area.min_x;
  const bool level = field_side_max ? from.x <= area.max_x : from.x >= area.min_x;
  bool upper;
  if (level && from.y > area.max_y) {
    upper = true;  // beside the area: round its own corner first
  } else if (level && from.y < area.min_y) {
    upper = false;
  } else {
    upper = to.y >= centre.y;  // in front: to the corner on the target's side
  }
  return ClampToField(*view.field, {fx, upper ? area.max_y : area.min_y},
                      0.5 * view.robot_size);
}

Vec2 CoverPoint(const TeamView& view, const PrincipleParams& p) {
  const Vec2 ball = view.ball.pos;
  Vec2 dir = (OwnGoalCentre(view) - ball).Normalized();
  if (dir == Vec2{}) dir = {-1.0, 0.0};
  return ClampToField(*view.field, ball + dir * p.ball_standoff, 0.5 * view.robot_size);
}

int GuardBallGoers(const TeamView& view, int preferred, Plan& plan,
                   const PrincipleParams& p) {
  int keep = -1;
  if (preferred >= 0 && preferred < kRobotsPerTeam && plan[preferred].goes_for_ball) {
    keep = preferred;
  }
  for (int r = 0; r < kRobotsPerTeam && keep < 0; ++r) {
    if (plan[r].goes_for_ball) keep = r;
  }
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (r != keep && plan[r].goes_for_ball)
      Redirect(view, r, CoverPoint(view, p), plan[r], p);
  }
  return keep;
}

int TheirGoalkeeper(const TeamView& view) {
  const Rect area = GoalArea(*view.field, +1);
  const Vec2 goal = TheirGoalCentre(view);
  int keeper = -1;
  for (int j = 0; j < kRobotsPerTeam; ++j) {
    if (!RobotInArea(area, view.them[j].pos, view.robot_size)) continue;
    if (keeper < 0 ||
        Distance(view.them[j].pos, goal) < Distance(view.them[keeper].pos, goal)) {
      keeper = j;
    }
  }
  return keeper;
}

void GuardTheirGoalkeeper(const TeamView& view, Plan& plan, const PrincipleParams& p) {
  const int keeper = TheirGoalkeeper(view);
  if (keeper < 0) return;
  const Vec2 k = view.them[keeper].pos;
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    const BodyState& self = view.us[r];
    const Vec2 away = self.pos - k;
    if (away.Norm() >= p.keeper_keep_off) continue;
    const WheelCommand& w = plan[r].wheels;
    const double forward = 0.5 * (w.left + w.right);
    const Vec2 motion = UnitFromAngle(self.heading) * forward;
    if (motion.Dot(away) > 0.0) continue;  // moving away: no push
    // Straight away from it (either end leads, so it need not turn), out of its area.
    const Vec2 back =
        ClampToField(*view.field, k + away.Normalized() * (2.0 * p.keeper_keep_off),
                     0.5 * view.robot_size);
    Redirect(view, r, PushOut(view, GoalArea(*view.field, +1), back, p.area_margin),
             plan[r], p);
    // At full speed, not slowing on the way: a contact held for a few ticks is a foul.
    plan[r].wheels = DriveTowards(view, r, plan[r].target, p.skills.max_speed, p.skills);
  }
}

void GuardAreas(const TeamView& view, int ball_goer, Plan& plan,
                const PrincipleParams& p) {
  const FieldGeometry& f = *view.field;
  // Own goal area: the goalkeeper's alone. Targets inside are held at its edge, and a
  // path through it goes round its corner (a second defender there is an immediate
  // penalty, so passing through is not safe either).
  const Rect own_goal_area = GoalArea(f, -1);
  const Rect no_go = Grow(own_goal_area, p.area_margin);
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    const Vec2 pos = view.us[r].pos;
    if (StrictlyInside(no_go, plan[r].target)) {
      Redirect(view, r, PushOut(view, own_goal_area, plan[r].target, p.area_margin),
               plan[r], p);
    }
    // Where it will be shortly at its present velocity: a robot heading in (say, lining
    // up a kick behind a ball near the area) brakes, by driving back the way it came
    // (the motors' lag makes a mere stop overshoot); one already in the margin takes
    // the nearest way out; a path through the area goes round its corner. These only
    // correct the way there: a robot going for the ball still is.
    const bool goes = plan[r].goes_for_ball;
    const Vec2 vel = view.us[r].vel;
    const Vec2 ahead =
        ClampToField(*view.field, pos + vel * p.area_lookahead, 0.5 * view.robot_size);
    if (StrictlyInside(no_go, pos)) {
      // Out past the margin (or it would stop on the no-go edge and stay there), at
      // full speed: lingering there is how robots get pushed in.
      Redirect(view, r, PushOut(view, own_goal_area, pos, 2.0 * p.area_margin), plan[r],
               p);
      plan[r].wheels =
          DriveTowards(view, r, plan[r].target, p.skills.max_speed, p.skills);
    } else if (StrictlyInside(no_go, ahead)) {
      Redirect(
          view, r,
          ClampToField(*view.field, pos - vel * p.area_lookahead, 0.5 * view.robot_size),
          plan[r], p);
    } else if (SegmentCrosses(no_go, pos, plan[r].target)) {
      const Rect round = Grow(no_go, p.area_margin);
      Redirect(view, r, DetourCorner(view, round, pos, plan[r].target), plan[r], p);
    }
    plan[r].goes_for_ball = goes;
  }
  // Own penalty area: one of its places is the goalkeeper's.
  LimitArea(view, PenaltyArea(f, -1), kMaxDefendersInPenaltyArea - 1, ball_goer, plan, p);
  // Opponents' goal area.
  LimitArea(view, GoalArea(f, +1), kMaxAttackersInGoalArea, ball_goer, plan, p);
}

}  // namespace pitchlab
