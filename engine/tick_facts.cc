#include "engine/tick_facts.h"

namespace pitchlab {

bool RobotInArea(const Rect& area, Vec2 pos, double robot_size) {
  const double half = 0.5 * robot_size;
  // Strictly more than half: a robot straddling a line exactly is not "in".
  return area.OverlapWithSquare(pos, half) > 0.5 * robot_size * robot_size;
}

namespace {

AreaCounts CountAreasNow(const TickFacts& facts, int team) {
  const FieldGeometry& field = *facts.field;
  const WorldState& world = *facts.world;
  // A team defends the goal opposite to the one it attacks.
  const int own_goal = -AttackSign(team, world.half);
  const Rect own_goal_area = GoalArea(field, own_goal);
  const Rect own_penalty_area = PenaltyArea(field, own_goal);
  const Rect opponent_goal_area = GoalArea(field, -own_goal);

  AreaCounts counts;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    const Vec2 pos = world.robots[team][r].pos;
    if (RobotInArea(own_goal_area, pos, facts.robot_size)) {
      ++counts.own_goal_area;
      counts.own_goal_area_mask |= static_cast<std::uint8_t>(1u << r);
    }
    if (RobotInArea(own_penalty_area, pos, facts.robot_size)) ++counts.own_penalty_area;
    if (RobotInArea(opponent_goal_area, pos, facts.robot_size)) {
      ++counts.opponent_goal_area;
    }
  }
  return counts;
}

}  // namespace

AreaCounts CountAreas(const TickFacts& facts, int team) {
  return facts.areas ? (*facts.areas)[team] : CountAreasNow(facts, team);
}

std::array<AreaCounts, kTeams> CountAllAreas(const TickFacts& facts) {
  return {CountAreasNow(facts, 0), CountAreasNow(facts, 1)};
}

}  // namespace pitchlab
