#include "strategies/foreign/simurosot/coordinates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pitchlab::simurosot {

namespace {

constexpr double kDegreesPerRadian = 180.0 / kPi;

}  // namespace

SideRule ParseSideRule(const std::string& text, const std::string& what) {
  if (text == "colour") return SideRule::kColour;
  if (text == "left") return SideRule::kLeft;
  if (text == "right") return SideRule::kRight;
  if (text == "home") return SideRule::kHome;
  if (text == "away") return SideRule::kAway;
  throw std::invalid_argument(
      what + ": side '" + text +
      "' is not allowed; allowed: colour, left, right, home, away");
}

FieldSide SimulatorSide(TeamColour colour) {
  return colour == TeamColour::kBlue ? FieldSide::kRight : FieldSide::kLeft;
}

FieldSide SideInHalf(SideRule rule, int half, TeamColour colour) {
  switch (rule) {
    case SideRule::kColour:
      return SimulatorSide(colour);
    case SideRule::kLeft:
      return FieldSide::kLeft;
    case SideRule::kRight:
      return FieldSide::kRight;
    case SideRule::kHome:
      return half == 0 ? FieldSide::kLeft : FieldSide::kRight;
    case SideRule::kAway:
      return half == 0 ? FieldSide::kRight : FieldSide::kLeft;
  }
  return FieldSide::kLeft;
}

TeamColour ParseTeamColour(const std::string& text, const std::string& what) {
  if (text == "blue") return TeamColour::kBlue;
  if (text == "yellow") return TeamColour::kYellow;
  throw std::invalid_argument(what + ": colour '" + text +
                              "' is not allowed; allowed: blue, yellow");
}

FieldExtent ExtentOf(const TeamView& view) {
  if (view.field == nullptr) return {};
  return {view.field->HalfLength(), view.field->HalfWidth()};
}

Vector3D ToInches(Vec2 view_pos, FieldSide side, FieldExtent extent) {
  const Vec2 p = side == FieldSide::kLeft ? view_pos : -view_pos;
  return {kLeftWall + (p.x + extent.half_length) / kMetresPerInch,
          kBottomWall + (p.y + extent.half_width) / kMetresPerInch, 0.0};
}

Vec2 FromInches(const Vector3D& pos, FieldSide side, FieldExtent extent) {
  const Vec2 p{(pos.x - kLeftWall) * kMetresPerInch - extent.half_length,
               (pos.y - kBottomWall) * kMetresPerInch - extent.half_width};
  return side == FieldSide::kLeft ? p : -p;
}

double ToDegrees(double view_heading, FieldSide side) {
  const double d = view_heading * kDegreesPerRadian;
  return WrapDegrees(side == FieldSide::kLeft ? d : d + 180.0);
}

double FromDegrees(double rotation, FieldSide side) {
  const double d = side == FieldSide::kLeft ? rotation : rotation - 180.0;
  return WrapAngle(d / kDegreesPerRadian);
}

Bounds FieldBounds() {
  return {static_cast<long>(SIMUROSOT_FLEFTX), static_cast<long>(SIMUROSOT_FRIGHTX),
          static_cast<long>(SIMUROSOT_FTOP), static_cast<long>(SIMUROSOT_FBOT)};
}

Bounds GoalBounds() {
  return {static_cast<long>(SIMUROSOT_GLEFT), static_cast<long>(SIMUROSOT_GRIGHT),
          static_cast<long>(SIMUROSOT_GTOPY), static_cast<long>(SIMUROSOT_GBOTY)};
}

long GameStateCode(GameState state) { return static_cast<long>(state); }

long WhosBallCode(RestartOwner owner, TeamColour us) {
  const long ours = us == TeamColour::kBlue ? SIMUROSOT_BLUE_BALL : SIMUROSOT_YELLOW_BALL;
  const long theirs =
      us == TeamColour::kBlue ? SIMUROSOT_YELLOW_BALL : SIMUROSOT_BLUE_BALL;
  switch (owner) {
    case RestartOwner::kAnyone:
      return SIMUROSOT_ANYONES_BALL;
    case RestartOwner::kUs:
      return ours;
    case RestartOwner::kThem:
      return theirs;
  }
  return SIMUROSOT_ANYONES_BALL;
}

double WheelSpeed(double units, double max_wheel_speed) {
  if (!std::isfinite(units)) return 0.0;
  return std::clamp(units, -kMaxWheelUnits, kMaxWheelUnits) / kMaxWheelUnits *
         max_wheel_speed;
}

double WheelUnits(double speed, double max_wheel_speed) {
  return speed / max_wheel_speed * kMaxWheelUnits;
}

void FillEnvironment(const TeamView& view, FieldSide side, TeamColour us,
                     const Vector3D& last_ball, Environment* env) {
  const FieldExtent extent = ExtentOf(view);
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    env->home[i].pos = ToInches(view.us[i].pos, side, extent);
    env->home[i].rotation = ToDegrees(view.us[i].heading, side);
    env->opponent[i].pos = ToInches(view.them[i].pos, side, extent);
    env->opponent[i].rotation = ToDegrees(view.them[i].heading, side);
  }
  const Vector3D ball = ToInches(view.ball.pos, side, extent);
  env->currentBall.pos = ball;
  env->lastBall.pos = last_ball;
  env->predictedBall.pos = {2.0 * ball.x - last_ball.x, 2.0 * ball.y - last_ball.y, 0.0};
  env->fieldBounds = FieldBounds();
  env->goalBounds = GoalBounds();
  env->gameState = GameStateCode(view.game_state);
  env->whosBall = WhosBallCode(view.restart_owner, us);
}

TeamCommand CommandFromEnvironment(const Environment& env, double max_wheel_speed) {
  TeamCommand cmd;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    cmd.wheels[i] = {WheelSpeed(env.home[i].velocityLeft, max_wheel_speed),
                     WheelSpeed(env.home[i].velocityRight, max_wheel_speed)};
  }
  return cmd;
}

}  // namespace pitchlab::simurosot
