// The ball play shared by the roles that go for the ball (active defender, attacker,
// a restart's kicker, the goalkeeper's clearance): possession, the choice of where to
// shoot, and going for the ball with the shared kick skill.
#include <cmath>

#include "strategies/principle/behaviours.h"
#include "strategies/skills/skills.h"

namespace pitchlab {

bool HasPossession(const TeamView& view, int robot, const PrincipleParams& p) {
  return Distance(view.us[robot].pos, view.ball.pos) <= p.possession_distance;
}

bool TeammateInTheWay(const TeamView& view, int robot, const WheelCommand& w,
                      const PrincipleParams& p) {
  const double forward = 0.5 * (w.left + w.right);
  if (forward == 0.0) return false;
  const BodyState& self = view.us[robot];
  const Vec2 motion = UnitFromAngle(self.heading) * (forward > 0.0 ? 1.0 : -1.0);
  auto blocks = [&](Vec2 other) {
    const Vec2 rel = other - self.pos;
    return rel.Norm() < p.skills.avoid_radius && rel.Dot(motion) > 0.0 &&
           std::abs(motion.Cross(rel)) < view.robot_size;
  };
  for (int j = 0; j < kRobotsPerTeam; ++j) {
    if (j != robot && blocks(view.us[j].pos)) return true;
  }
  return false;
}

Vec2 ShotTarget(const TeamView& view, int robot, Vec2 ball, const ShotChoice& choice) {
  const Vec2 through = (ball - view.us[robot].pos).Normalized();
  if (through != Vec2{} && choice.acceptable && choice.acceptable(ball, through)) {
    // Only the direction matters to the kick: half a field's length along it.
    return ball + through * view.field->HalfLength();
  }
  return choice.preferred;
}

Intent GoForBall(const TeamView& view, int robot, const ShotChoice& choice,
                 const PrincipleParams& p) {
  Intent intent;
  intent.goes_for_ball = true;
  intent.target = HasPossession(view, robot, p)
                      ? view.ball.pos
                      : PredictInterception(view, robot, p.skills).point;
  const Vec2 shot = ShotTarget(view, robot, intent.target, choice);
  intent.wheels = KickBall(view, robot, intent.target, shot, p.skills);
  // The kick does not look out for robots; a teammate in the way would be pushed (and
  // push back) instead of walked round.
  if (TeammateInTheWay(view, robot, intent.wheels, p)) {
    intent.wheels = GoToPointAvoiding(view, robot, intent.target, p.skills);
  }
  return intent;
}

bool Forward(Vec2 direction, double cone) { return direction.x >= std::cos(cone); }

bool OnTarget(const FieldGeometry& field, Vec2 ball, Vec2 direction, double shot_margin) {
  if (direction.x <= 0.0) return false;
  const double y = ball.y + direction.y * (field.HalfLength() - ball.x) / direction.x;
  return std::abs(y) <= field.HalfGoalWidth() - shot_margin;
}

}  // namespace pitchlab
