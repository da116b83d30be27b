// The geometry of FIRA's automatic referee (fira-simurosot/Referee, Simuro5v5/Referee.cs
// and Square.cs; engine/referee/RULES.md, The fira profile), on pitchlab's field:
//  - its areas reach from the area's front line to the back of the goal (|x| up to
//    length/2 + goal_depth), and "in" is strict: min < x < max and min < y < max;
//  - a robot is in an area when its centre is;
//  - its goalkeeper is the robot whose centre is in its own goal area: the previous
//    tick's keeper while it stays there, else the highest-numbered robot there; none
//    when the area is empty (FiraGoalkeepers);
//  - two robots touch when the edges of their squares (side kFiraRobotSquare, turned
//    by their headings) cross or touch.
#pragma once

#include <array>

#include "engine/field_geometry.h"
#include "engine/world_state.h"

namespace pitchlab {

// The official referee's robot square (m): its Const robot length, 7.87 cm (Square's
// half side 3.9341 cm). It is the referee's, not the physics': with pitchlab's default
// 7.5 cm robots, bodies in contact always have crossing squares; FIRASim's 10 cm
// bodies must overlap diagonally for theirs to.
inline constexpr double kFiraRobotSquare = 2.0 * 0.039341;

// The official penalty ("big") and goal ("small") areas of the goal at x = goal_sign *
// length/2, reaching to the back of the goal.
Rect FiraPenaltyArea(const FieldGeometry& f, int goal_sign);
Rect FiraGoalArea(const FieldGeometry& f, int goal_sign);
// Strictly inside (the official UprightRectangle.ContainsPoint).
bool FiraInside(const Rect& r, Vec2 p);
// How many of `team`'s robots have their centre strictly inside `area`.
int FiraCount(const WorldState& w, int team, const Rect& area);

// Whether two robots' official squares touch or cross (Square.IsCrossedBy: an edge of
// one meets an edge of the other); `side` (m) other than the official one for tests.
bool FiraSquaresTouch(const BodyState& a, const BodyState& b,
                      double side = kFiraRobotSquare);

// Each team's goalkeeper by the official rule, remembered from tick to tick (the
// referee's lastGoalID: kept across restarts, as the official referee keeps it).
class FiraGoalkeepers {
 public:
  // Updates both teams' keepers from `w` (each team's own goal area in w's half).
  void Observe(const WorldState& w, const FieldGeometry& f);
  // Robot index of `team`'s goalkeeper, -1 when none.
  int of(int team) const { return keeper_[team]; }

 private:
  std::array<int, kTeams> keeper_{-1, -1};
};

}  // namespace pitchlab
