#include "engine/field_geometry.h"

#include <algorithm>
#include <stdexcept>

namespace pitchlab {

double Rect::OverlapWithSquare(Vec2 c, double h) const {
  const double w = std::min(max_x, c.x + h) - std::max(min_x, c.x - h);
  const double d = std::min(max_y, c.y + h) - std::max(min_y, c.y - h);
  return (w > 0.0 && d > 0.0) ? w * d : 0.0;
}

static Rect AreaAtGoal(const FieldGeometry& f, int goal_sign, double width,
                       double depth) {
  const double line = goal_sign * f.HalfLength();
  const double inner = line - goal_sign * depth;
  return {std::min(line, inner), -0.5 * width, std::max(line, inner), 0.5 * width};
}

Rect GoalArea(const FieldGeometry& f, int goal_sign) {
  return AreaAtGoal(f, goal_sign, f.goal_area_width, f.goal_area_depth);
}

Rect PenaltyArea(const FieldGeometry& f, int goal_sign) {
  return AreaAtGoal(f, goal_sign, f.penalty_area_width, f.penalty_area_depth);
}

Vec2 PenaltySpot(const FieldGeometry& f, int goal_sign) {
  return {goal_sign * (f.HalfLength() - f.penalty_spot_distance), 0.0};
}

Vec2 GoalCentre(const FieldGeometry& f, int goal_sign) {
  return {goal_sign * f.HalfLength(), 0.0};
}

Vec2 FreeBallSpot(const FieldGeometry& f, Vec2 p) {
  const double sx = p.x < 0.0 ? -1.0 : 1.0;
  const double sy = p.y < 0.0 ? -1.0 : 1.0;
  return {sx * (f.HalfLength() - f.free_ball_spot_from_goal_line),
          sy * (f.HalfWidth() - f.free_ball_spot_from_side_wall)};
}

bool InsidePlayingVolume(const FieldGeometry& f, Vec2 p) {
  const double ax = std::abs(p.x), ay = std::abs(p.y);
  if (ax > f.HalfLength()) {  // behind a goal line: only inside the goal box
    return ax <= f.HalfLength() + f.goal_depth && ay <= f.HalfGoalWidth();
  }
  if (ay > f.HalfWidth()) return false;
  // Corner triangle: the hypotenuse cuts the corner at distance `corner_triangle` along
  // each wall.
  const double dx = f.HalfLength() - ax, dy = f.HalfWidth() - ay;
  return dx + dy >= f.corner_triangle;
}

FieldGeometry FieldPreset(std::string_view name) {
  if (name == "mirosot") {
    FieldGeometry f;  // the defaults are the MiroSot middle league's field
    f.name = "mirosot";
    return f;
  }
  if (name == "vsss") {
    // IEEE Very Small Size Soccer (3 vs 3 field; robots of the same 0.075 m size).
    FieldGeometry f;
    f.name = "vsss";
    f.length = 1.50;
    f.width = 1.30;
    f.goal_width = 0.40;
    f.goal_depth = 0.10;
    f.goal_area_width = 0.70;
    f.goal_area_depth = 0.15;
    f.penalty_area_width = 0.80;
    f.penalty_area_depth = 0.35;
    f.penalty_spot_distance = 0.375;
    f.free_ball_spot_from_goal_line = 0.375;
    f.free_ball_spot_from_side_wall = 0.25;
    f.centre_circle_radius = 0.20;
    return f;
  }
  throw std::invalid_argument("unknown field preset '" + std::string(name) +
                              "'; allowed: mirosot, vsss");
}

std::vector<std::string> FieldPresetNames() { return {"mirosot", "vsss"}; }

}  // namespace pitchlab
