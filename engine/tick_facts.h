// What happened in one decision tick, read after the physics step (Box2D-style events
// read after the step, never callbacks). The referee rules and the statistics consume
// it; tests build it by hand to script positions.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "engine/field_geometry.h"
#include "engine/world_state.h"

namespace pitchlab {

// Area counts of one team: a robot is "in" an area when over half of it is inside
// (engine/referee/RULES.md, In an area). `goal_sign` of its own goal comes from the
// world's half.
struct AreaCounts {
  int own_goal_area = 0;
  int own_penalty_area = 0;
  int opponent_goal_area = 0;
  std::uint8_t own_goal_area_mask = 0;  // bit r: robot r in its own goal area
};

struct TickFacts {
  const WorldState* world = nullptr;  // after the step
  const FieldGeometry* field = nullptr;
  double robot_size = 0.075;     // (m)
  double ball_radius = 0.02135;  // (m)
  double dt = 1.0 / 60.0;        // decision period (s)
  Vec2 ball_prev;                // ball position one tick earlier (m)
  // Bit r set: robot r of that team touched the ball during this tick.
  std::array<std::uint8_t, kTeams> ball_touch{0, 0};
  // Bit r set: robot r of team (1 - t) touched team t's goalkeeper (robot 0).
  std::array<std::uint8_t, kTeams> goalkeeper_contacts{0, 0};
  // Both teams' area counts, when counted once for the tick (Match::Step, with
  // CountAllAreas): three rules read them, and counting them once per rule was ~4% of a
  // match. Empty (facts scripted by hand in tests): CountAreas counts on demand.
  std::optional<std::array<AreaCounts, kTeams>> areas;
};

AreaCounts CountAreas(const TickFacts& facts, int team);
// Both teams' counts from the world, ignoring `facts.areas` (to fill it).
std::array<AreaCounts, kTeams> CountAllAreas(const TickFacts& facts);
// True when over half of the robot's square (axis-aligned approximation of its
// footprint, rotated squares differ by <= 21% in area) lies inside `area`.
bool RobotInArea(const Rect& area, Vec2 pos, double robot_size);

}  // namespace pitchlab
