// The playing field as data. All lengths in metres, in the world frame: origin at the
// field centre, x along the length (goals at x = -length/2 and +length/2), y across.
// A new field (another league) is a new preset table, not new code.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/vec2.h"

namespace pitchlab {

struct FieldGeometry {
  std::string name;
  double length = 2.20;           // inside the walls, along x (m)
  double width = 1.80;            // inside the walls, along y (m)
  double wall_thickness = 0.025;  // as built (m); physics uses solid blocks behind it
  double corner_triangle = 0.07;  // legs of the isosceles corner triangles (m)
  double goal_width = 0.40;       // goal mouth, along y (m)
  double goal_depth = 0.15;       // behind the goal line (m)
  double goal_area_width = 0.50;  // along the goal line (m)
  double goal_area_depth = 0.15;  // from the goal line into the field (m)
  double penalty_area_width =
      0.80;  // along the goal line (m); the arc is ignored, as the
  double penalty_area_depth = 0.35;             //   2018 automatic referee does (m)
  double penalty_spot_distance = 0.375;         // from the goal line (m)
  double free_ball_spot_from_goal_line = 0.55;  // (m)
  double free_ball_spot_from_side_wall = 0.30;  // (m)
  double centre_circle_radius = 0.25;           // (m)

  double HalfLength() const { return 0.5 * length; }
  double HalfWidth() const { return 0.5 * width; }
  double HalfGoalWidth() const { return 0.5 * goal_width; }

  friend bool operator==(const FieldGeometry&, const FieldGeometry&) = default;
};

// An axis-aligned rectangle (m), used for areas.
struct Rect {
  double min_x, min_y, max_x, max_y;
  bool Contains(Vec2 p) const {
    return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y;
  }
  // Area (m^2) of the intersection with the axis-aligned square centred at `c` with half
  // side `h`; used for "over half the robot inside".
  double OverlapWithSquare(Vec2 c, double h) const;
};

// `goal_sign` is -1 for the goal at x = -length/2 and +1 for the goal at +length/2.
Rect GoalArea(const FieldGeometry& f, int goal_sign);
Rect PenaltyArea(const FieldGeometry& f, int goal_sign);
Vec2 PenaltySpot(const FieldGeometry& f, int goal_sign);
Vec2 GoalCentre(const FieldGeometry& f, int goal_sign);  // middle of the goal line
// Free-ball spot of the quarter holding `p` (x side and y side of the centre lines).
Vec2 FreeBallSpot(const FieldGeometry& f, Vec2 p);
// True when the point lies inside the walls (corner triangles excluded) or inside a goal.
bool InsidePlayingVolume(const FieldGeometry& f, Vec2 p);

// Presets: "mirosot" (FIRA MiroSot / SimuroSot middle league, 2.20 x 1.80) and "vsss"
// (IEEE Very Small Size Soccer, 1.50 x 1.30). Throws std::invalid_argument naming the
// allowed presets for an unknown name.
FieldGeometry FieldPreset(std::string_view name);
std::vector<std::string> FieldPresetNames();

}  // namespace pitchlab
