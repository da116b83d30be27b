// Conversions between pitchlab's team view (metres and radians, origin at the field
// centre, the team attacking +x) and SimuroSot's absolute field (inches and degrees,
// x right and y up from outside the bottom-left corner; strategies/foreign/simurosot/
// simurosot_api.h), for the loader of SimuroSot libraries and for `simurosot_default`.
//
// The SimuroSot field is fixed by the simulator's inch constants: the left wall (the left
// goal line) at x = 6.8118, the bottom wall at y = 6.3730, and
//   inches = wall + centimetres / 2.54
// (strategies/foreign/simurosot/README.md, Field constants). Which goal a SimuroSot team
// defends is absolute; the view's own goal is
// always at -x. `FieldSide` says which of the two it is:
//   kLeft:  the view as it is, shifted: own goal on the left (x = 6.8118 in), heading
//           unchanged;
//   kRight: the view turned by 180 degrees about the centre: own goal on the right
//           (x = 93.4259 in), heading + 180 degrees.
// Both are rotations, so left and right wheels stay where they are: a wheel command
// needs no conversion beyond its units.
#pragma once

#include <string>

#include "engine/team.h"
#include "engine/vec2.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

namespace pitchlab::simurosot {

inline constexpr double kMetresPerInch = 0.0254;
inline constexpr double kLeftWall = SIMUROSOT_FLEFTX;    // (in)
inline constexpr double kRightWall = SIMUROSOT_FRIGHTX;  // (in)
inline constexpr double kBottomWall = SIMUROSOT_FBOT;    // (in)
inline constexpr double kTopWall = SIMUROSOT_FTOP;       // (in)
inline constexpr double kMaxWheelUnits = 125.0;          // |velocityLeft/Right| limit

// Which goal the SimuroSot team defends.
enum class FieldSide { kLeft, kRight };

// Our colour in SimuroSot's whosBall codes. In the simulator the blue team defends the
// right goal and the yellow team the left one (strategies/foreign/simurosot/README.md,
// Sides and colours).
enum class TeamColour { kBlue, kYellow };
// Parses "blue", "yellow"; std::invalid_argument otherwise.
TeamColour ParseTeamColour(const std::string& text, const std::string& what);
// The goal the simulator gives a colour: blue right, yellow left.
FieldSide SimulatorSide(TeamColour colour);

// How the loader picks the side each half (the `side` parameter):
//   kColour (the default): the simulator's goal for the team's colour (blue right,
//          yellow left), every half: the library never sees sides change;
//   kLeft / kRight: always that goal;
//   kHome: the real world frame of pitchlab's home team: left in the first half,
//          right in the second (sides change at half time); kAway: the opposite.
// The view does not say whether a team is home or away, so kHome/kAway give the true
// absolute field only when the team really plays on that side; either way the field a
// library sees is consistent (its own goal, its robots, the opponents).
enum class SideRule { kColour, kLeft, kRight, kHome, kAway };
// Parses "colour", "left", "right", "home", "away"; std::invalid_argument naming `what`
// and the allowed values otherwise.
SideRule ParseSideRule(const std::string& text, const std::string& what);
FieldSide SideInHalf(SideRule rule, int half, TeamColour colour);

// Half the field's length and width in metres: the SimuroSot inch frame is made for the
// 2.20 x 1.80 m field (FIRA middle league); other presets are mapped with the same wall
// origin and their own size.
struct FieldExtent {
  double half_length = 1.10;
  double half_width = 0.90;
};
FieldExtent ExtentOf(const TeamView& view);

// Points (view metres <-> SimuroSot inches; z is 0).
Vector3D ToInches(Vec2 view_pos, FieldSide side, FieldExtent extent = {});
Vec2 FromInches(const Vector3D& pos, FieldSide side, FieldExtent extent = {});
// Headings (view radians <-> SimuroSot degrees in [-180, 180)).
double ToDegrees(double view_heading, FieldSide side);
double FromDegrees(double rotation, FieldSide side);

// The simulator's bounds: fieldBounds {left 6, right 93, top 77, bottom 6} and
// goalBounds {left 2, right 97, top 49, bottom 33}, the inch constants truncated.
Bounds FieldBounds();
Bounds GoalBounds();

// env->gameState for a game state (the engine's GameState uses SimuroSot's codes).
long GameStateCode(GameState state);
// env->whosBall: 0 anyone's; else the colour of the team the restart favours, ours
// being `us`.
long WhosBallCode(RestartOwner owner, TeamColour us);

// Wheel units (-125 ... 125, clamped; non-finite -> 0) -> m/s, 125 <-> max_wheel_speed.
double WheelSpeed(double units, double max_wheel_speed);
// m/s -> wheel units (not clamped).
double WheelUnits(double speed, double max_wheel_speed);

// Writes the world of `view` into `env` as SimuroSot shows it to the team defending
// `side`: home[] and opponent[] poses, currentBall, lastBall = `last_ball`,
// predictedBall = the one-step linear prediction current + (current - last), bounds,
// gameState and whosBall. The wheel commands (velocityLeft/Right) and userData are left
// as they are.
void FillEnvironment(const TeamView& view, FieldSide side, TeamColour us,
                     const Vector3D& last_ball, Environment* env);

// The wheel commands in `env->home` as pitchlab wheel speeds (m/s).
TeamCommand CommandFromEnvironment(const Environment& env, double max_wheel_speed);

}  // namespace pitchlab::simurosot
