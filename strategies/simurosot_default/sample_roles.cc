#include "strategies/simurosot_default/sample_roles.h"

#include <algorithm>
#include <cmath>

#include "strategies/simurosot_default/sample_motion.h"

namespace pitchlab::sample_team {

double ShuttleHeading(const Robot* robot, const SampleParams& p) {
  if (p.shuttle_either_end && std::abs(WrapDegrees(robot->rotation - 90.0)) < 90.0) {
    return 90.0;
  }
  return -90.0;
}

void Shuttle(const Robot* robot, const Environment* env, double low, double high,
             const SampleParams& p, double* vl, double* vr) {
  // In Ay (inches below the top bound), like the sample. Facing -90 degrees, driving
  // forwards increases Ay; facing +90 it decreases it.
  const double ball_ay = env->fieldBounds.top - env->currentBall.pos.y;
  const double ay = env->fieldBounds.top - robot->pos.y;
  const double heading = ShuttleHeading(robot, p);
  const double forward_ay = heading < 0.0 ? 1.0 : -1.0;  // Ay change per forward unit

  double ay_direction = 0.0;  // +1: increase Ay, -1: decrease it
  if (ay > ball_ay + p.shuttle_deadband && ay > low) ay_direction = -1.0;
  if (ay < ball_ay - p.shuttle_deadband && ay < high) ay_direction = 1.0;
  if (ay < low) ay_direction = 1.0;
  if (ay > high) ay_direction = -1.0;
  double left = ay_direction * forward_ay * p.shuttle_speed;
  double right = left;

  // Hold the heading: the faster left wheel turns clockwise, the right anticlockwise.
  const double error = WrapDegrees(robot->rotation - heading);
  if (error > p.shuttle_heading_tolerance) {
    left += p.shuttle_heading_gain * std::abs(error);
  } else if (error < -p.shuttle_heading_tolerance) {
    right += p.shuttle_heading_gain * std::abs(error);
  }
  *vl = left;
  *vr = right;
}

void Goalie1(Robot* robot, const Environment* env, const SampleParams& p) {
  double vl = 0.0, vr = 0.0;
  Shuttle(robot, env, p.keeper_low, p.keeper_high, p, &vl, &vr);
  Velocity(robot, vl, vr);
}

void Defend(Robot* robot, const Environment* env, double low, double high,
            const SampleParams& p) {
  double vl = 0.0, vr = 0.0;
  Shuttle(robot, env, low, high, p, &vl, &vr);
  NearBound2(robot, vl, vr, env, p);
}

void Attack2(Robot* robot, const Environment* env, const SampleParams& p,
             bool may_enter_own_goal_area) {
  Vector3D t = p.attack_predicts ? env->predictedBall.pos : env->currentBall.pos;
  const Bounds& b = env->fieldBounds;
  t.y = std::clamp(t.y, b.bottom + p.attack_margin_y, b.top - p.attack_margin_y);
  t.x = std::clamp(t.x, b.left + p.attack_margin_x, b.right - p.attack_margin_x);

  // The team attacks towards -x, so "behind the ball" is +x.
  double aim_x = t.x;
  if (std::abs(robot->pos.y - t.y) > p.attack_level_band || t.x > robot->pos.x) {
    aim_x += p.attack_aim_offset;
  }
  // pitchlab: never into the own goal area (the right one), where a second defender
  // next to the goalkeeper is a penalty.
  if (p.avoid_own_goal_area && !may_enter_own_goal_area) {
    const double edge = SIMUROSOT_FRIGHTX - p.goal_area_depth - p.attack_area_clearance;
    const double mid_y = 0.5 * (SIMUROSOT_GTOPY + SIMUROSOT_GBOTY);
    const double half_width = 0.5 * p.goal_area_width + p.attack_area_clearance;
    if (aim_x > edge && std::abs(t.y - mid_y) < half_width) {
      // Wait at the edge: Position() slows down on the way (Attack2 would run on in)
      // and, there, the robot turns to face the ball and stops.
      if (std::hypot(robot->pos.x - edge, robot->pos.y - t.y) < p.goto_near_distance) {
        Angle(robot, DirectionDegrees(robot->pos.x, robot->pos.y, t.x, t.y), p);
      } else {
        Position(robot, edge, t.y, p);
      }
      return;
    }
  }
  const double aim = DirectionDegrees(robot->pos.x, robot->pos.y, aim_x, t.y);
  const double error = WrapDegrees(robot->rotation - aim);  // > 0: turn clockwise

  double vl = 0.0, vr = 0.0;
  if (std::abs(error) < p.attack_drive_angle) {
    vl = p.attack_speed;
    vr = p.attack_speed;
    if (error > 0.0) vr -= p.attack_steer;
    if (error < 0.0) vl -= p.attack_steer;
  } else if (error > 0.0) {
    vl += std::abs(error);  // pivot on the right wheel, clockwise
  } else {
    vr += std::abs(error);  // pivot on the left wheel, anticlockwise
  }
  NearBound2(robot, vl, vr, env, p);
}

void HoldLine(Robot* robot, const Environment* env, double line_x, double low,
              double high, double return_distance, bool keeper, const SampleParams& p) {
  if (std::abs(robot->pos.x - line_x) > return_distance) {
    const double top = env->fieldBounds.top;
    const double y = std::clamp(env->currentBall.pos.y, top - high, top - low);
    Position(robot, line_x, y, p);
    return;
  }
  const double turned = std::abs(WrapDegrees(robot->rotation - ShuttleHeading(robot, p)));
  if (p.shuttle_either_end && turned > p.align_angle && turned > p.turn_narrow_angle) {
    Angle(robot, 90.0, p);
    return;
  }
  if (keeper) {
    Goalie1(robot, env, p);
  } else {
    Defend(robot, env, low, high, p);
  }
}

int RestartTaker(const Environment* env, long our_colour, const SampleParams& p) {
  if (!p.restart_kicker) return -1;
  switch (env->gameState) {
    case SIMUROSOT_FREE_BALL:
      return 1;
    case SIMUROSOT_PLACE_KICK:
    case SIMUROSOT_PENALTY_KICK:
    case SIMUROSOT_FREE_KICK:
      return env->whosBall == our_colour ? 1 : -1;
    case SIMUROSOT_GOAL_KICK:
      return env->whosBall == our_colour ? 0 : -1;
    default:
      return -1;
  }
}

bool KeeperMeetsPenalty(const Environment* env, long our_colour, const SampleParams& p) {
  return p.keeper_meets_penalty && env->gameState == SIMUROSOT_PENALTY_KICK &&
         env->whosBall != our_colour && env->whosBall != SIMUROSOT_ANYONES_BALL;
}

void PlayDefaultTeam(Environment* env, long our_colour, const SampleParams& p,
                     int* roles) {
  PredictBall(env);
  int role[SIMUROSOT_PLAYERS_PER_SIDE];
  for (int i = 0; i < SIMUROSOT_PLAYERS_PER_SIDE; ++i) role[i] = kRoleOfRobot[i];
  const double goal_line = SIMUROSOT_FRIGHTX;  // the team defends the right goal
  const int taker = RestartTaker(env, our_colour, p);
  if (taker == 0) {
    // Our goal kick: the goalkeeper clears the ball (the sample's GOAL_KICK case).
    Attack2(&env->home[0], env, p, /*may_enter_own_goal_area=*/true);
  } else if (KeeperMeetsPenalty(env, our_colour, p)) {
    // Their penalty: the sample's MoonAttack(home[0]), straight at the predicted ball.
    Position(&env->home[0], env->predictedBall.pos.x, env->predictedBall.pos.y, p);
  } else {
    HoldLine(&env->home[0], env, goal_line - p.keeper_line, p.keeper_low, p.keeper_high,
             p.keeper_return_distance, /*keeper=*/true, p);
  }
  if (taker == 1) {
    Attack2(&env->home[1], env, p);
    role[1] = kRoleAttacker;
  } else {
    HoldLine(&env->home[1], env, goal_line - p.defender_line, p.defender1_low,
             p.defender1_high, p.defender_return_distance, /*keeper=*/false, p);
  }
  HoldLine(&env->home[2], env, goal_line - p.defender_line, p.defender2_low,
           p.defender2_high, p.defender_return_distance, /*keeper=*/false, p);
  Attack2(&env->home[3], env, p);
  Attack2(&env->home[4], env, p);
  if (roles != nullptr) {
    for (int i = 0; i < SIMUROSOT_PLAYERS_PER_SIDE; ++i) roles[i] = role[i];
  }
}

}  // namespace pitchlab::sample_team
