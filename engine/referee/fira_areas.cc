#include "engine/referee/fira_areas.h"

#include <cmath>

#include "engine/referee/rule_util.h"

namespace pitchlab {
namespace {

Rect AreaToGoalBack(const FieldGeometry& f, int goal_sign, double width, double depth) {
  const double front = f.HalfLength() - depth;
  const double back = f.HalfLength() + f.goal_depth;
  const double lo = goal_sign > 0 ? front : -back;
  const double hi = goal_sign > 0 ? back : -front;
  return {lo, -0.5 * width, hi, 0.5 * width};
}

// The square's corners, in order around it (Square.cs: two diagonal corners at the
// heading folded into [-45, 45] degrees plus 45, the other two a quarter turn away).
std::array<Vec2, 4> Corners(const BodyState& b, double side) {
  const double r = 0.5 * side * std::sqrt(2.0);
  const double a = b.heading + 0.25 * kPi;
  std::array<Vec2, 4> out;
  for (int k = 0; k < 4; ++k) {
    const double t = a + 0.5 * kPi * k;
    out[k] = {b.pos.x + r * std::cos(t), b.pos.y + r * std::sin(t)};
  }
  return out;
}

double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

// Segments ab and cd meet (touching counts), as Square.cs's LineCross decides it.
bool SegmentsMeet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 ac = c - a, ad = d - a, bc = c - b, bd = d - b;
  if (std::abs(Cross(ac, ad)) < 1e-10 && std::abs(Cross(bc, bd)) < 1e-10) {
    // Collinear: they meet when one's end lies within the other.
    return Dot(ac, bc) <= 0.0 || Dot(ad, bd) <= 0.0 || Dot(ac, ad) <= 0.0 ||
           Dot(bc, bd) <= 0.0;
  }
  const Vec2 ca = a - c, cb = b - c, da = a - d, db = b - d;
  return Cross(ac, ad) * Cross(bc, bd) <= 0.0 && Cross(ca, cb) * Cross(da, db) <= 0.0;
}

}  // namespace

Rect FiraPenaltyArea(const FieldGeometry& f, int goal_sign) {
  return AreaToGoalBack(f, goal_sign, f.penalty_area_width, f.penalty_area_depth);
}

Rect FiraGoalArea(const FieldGeometry& f, int goal_sign) {
  return AreaToGoalBack(f, goal_sign, f.goal_area_width, f.goal_area_depth);
}

bool FiraInside(const Rect& r, Vec2 p) {
  return p.x > r.min_x && p.x < r.max_x && p.y > r.min_y && p.y < r.max_y;
}

int FiraCount(const WorldState& w, int team, const Rect& area) {
  int n = 0;
  for (const BodyState& r : w.robots[team]) n += FiraInside(area, r.pos) ? 1 : 0;
  return n;
}

bool FiraSquaresTouch(const BodyState& a, const BodyState& b, double side) {
  const std::array<Vec2, 4> p = Corners(a, side), q = Corners(b, side);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (SegmentsMeet(p[i], p[(i + 1) % 4], q[j], q[(j + 1) % 4])) return true;
    }
  }
  return false;
}

void FiraGoalkeepers::Observe(const WorldState& w, const FieldGeometry& f) {
  for (int t = 0; t < kTeams; ++t) {
    const Rect area = FiraGoalArea(f, OwnGoalSign(t, w.half));
    int id = -1;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      if (!FiraInside(area, w.robots[t][r].pos)) continue;
      id = r;
      if (r == keeper_[t]) break;  // the previous keeper, still there, stays
    }
    keeper_[t] = id;
  }
}

}  // namespace pitchlab
