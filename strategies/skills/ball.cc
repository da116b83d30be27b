#include "strategies/skills/ball.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "strategies/skills/drive.h"
#include "strategies/skills/field.h"

namespace pitchlab {
namespace {

// How far inside the walls a robot's centre can get, with a little room to move.
double RobotWallMargin(const TeamView& view) { return 0.5 * view.robot_size + 0.01; }

}  // namespace

double BallStopTime(const BallState& ball, double deceleration) {
  const double speed = ball.vel.Norm();
  if (speed == 0.0) return 0.0;
  if (deceleration <= 0.0) return std::numeric_limits<double>::infinity();
  return speed / deceleration;
}

namespace {

// PredictBall for many times of one ball: its speed and stop time are worked out once.
class BallPath {
 public:
  BallPath(const BallState& ball, double deceleration)
      : ball_(ball),
        deceleration_(deceleration),
        speed_(ball.vel.Norm()),
        stop_(speed_ == 0.0         ? 0.0
              : deceleration <= 0.0 ? std::numeric_limits<double>::infinity()
                                    : speed_ / deceleration) {}
  Vec2 At(double t) const {
    if (speed_ == 0.0 || t <= 0.0) return ball_.pos;
    const double tt = std::min(t, stop_);
    const double travelled = speed_ * tt - 0.5 * deceleration_ * tt * tt;
    return ball_.pos + ball_.vel * (travelled / speed_);
  }
  // From this time on the ball lies still (0 for a ball at rest; infinite without
  // deceleration).
  double StillFrom() const { return stop_; }
  double speed() const { return speed_; }

 private:
  const BallState& ball_;
  double deceleration_, speed_, stop_;
};

}  // namespace

Vec2 PredictBall(const BallState& ball, double t, double deceleration) {
  return BallPath(ball, deceleration).At(t);
}

double BallYAtLine(const TeamView& view, double line_x, const SkillParams& p) {
  const BallState& b = view.ball;
  const double half_width = view.field->HalfWidth();
  const double gap = line_x - b.pos.x;
  double y = b.pos.y;
  const double speed = b.vel.Norm();
  if (speed > 0.0 && b.vel.x * gap > 0.0) {
    // Path length to the line, and the distance the ball rolls before it stops.
    const double path = gap * speed / b.vel.x;
    const double reach = p.ball_deceleration > 0.0
                             ? speed * speed / (2.0 * p.ball_deceleration)
                             : std::numeric_limits<double>::infinity();
    if (path <= reach) y = b.pos.y + b.vel.y * (path / speed);
  }
  return std::clamp(y, -half_width, half_width);
}

Interception PredictInterception(const TeamView& view, int robot, const SkillParams& p) {
  const Vec2 self = view.us[robot].pos;
  const double contact = 0.5 * view.robot_size + view.ball_radius;
  const double margin = view.ball_radius;
  const double step = view.dt > 0.0 ? view.dt : 1.0 / 60.0;
  const int steps = static_cast<int>(std::ceil(p.intercept_horizon / step));
  const BallPath path(view.ball, p.ball_deceleration);
  // Reached at sample k when the robot covers the gap by then (k * step: the sample's
  // time, computed the same way everywhere below).
  auto reached = [&](double gap, int k) { return gap <= p.intercept_speed * (k * step); };
  Vec2 point = view.ball.pos;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    point = ClampToField(*view.field, path.At(t), margin);
    const double gap = Distance(self, point) - contact;
    if (reached(gap, k)) return {point, t, true};
    if (t >= path.StillFrom() && p.intercept_speed > 0.0) {
      // The ball lies still from here on, so the first later sample that is reached
      // follows from the gap: estimate it, then settle it with the same test.
      const double estimate = std::ceil(gap / (p.intercept_speed * step));
      int first = !(estimate <= steps) ? steps + 1  // also a NaN gap
                                       : std::max(k + 1, static_cast<int>(estimate));
      while (first > k + 1 && reached(gap, first - 1)) --first;
      while (first <= steps && !reached(gap, first)) ++first;
      if (first <= steps) return {point, first * step, true};
      break;
    }
    // Between samples the (clamped) ball moves at most speed * step (it never speeds
    // up while it decelerates) and the robot's
    // reach grows by intercept_speed * step, so the shortfall shrinks by at most their
    // sum per sample: samples that cannot close it are skipped. One sample of margin
    // (a millimetre or more) keeps every skipped sample far from the test's rounding,
    // so the answer is the one sampling every step gives.
    const double per_sample = (path.speed() + p.intercept_speed) * step;
    const double shortfall = gap - p.intercept_speed * t;
    if (k + 1 < steps && p.ball_deceleration >= 0.0 && per_sample > 0.0 &&
        shortfall > 2.0 * per_sample) {
      const double skip = std::floor(shortfall / per_sample) - 1.0;  // >= 1
      // Samples k + 1 ... k + skip fall short; the last sample is always tried.
      k = static_cast<int>(std::min(k + skip, static_cast<double>(steps - 1)));
    }
  }
  return {point, steps * step, false};
}

WheelCommand InterceptBall(const TeamView& view, int robot, const SkillParams& p) {
  return GoToPoint(view, robot, PredictInterception(view, robot, p).point, p);
}

Vec2 KickDirection(const TeamView& view, Vec2 ball, Vec2 target, const SkillParams& p) {
  Vec2 u = (target - ball).Normalized();
  if (u == Vec2{}) u = {1.0, 0.0};
  // Turn the line until its lining-up point is inside the walls: pull the point in,
  // aim from there through the ball, repeat (a few rounds settle it; a ball deep in a
  // corner keeps the last direction).
  const double margin = RobotWallMargin(view);
  for (int round = 0; round < 8; ++round) {
    const Vec2 behind = ball - u * p.kick_behind_distance;
    const Vec2 reachable = ClampToField(*view.field, behind, margin);
    if (reachable == behind) break;
    const Vec2 through = (ball - reachable).Normalized();
    if (through == Vec2{}) break;
    u = through;
  }
  return u;
}

KickPhase KickPhaseFor(Vec2 robot_pos, double heading, Vec2 ball, Vec2 direction,
                       const SkillParams& p) {
  const Vec2 rel = robot_pos - ball;
  const double along = rel.Dot(direction);      // < 0: behind the ball
  const double lateral = direction.Cross(rel);  // > 0: left of the line
  if (along > -0.5 * p.kick_behind_distance) return KickPhase::kGoRound;
  if (std::abs(lateral) > p.kick_align_distance) return KickPhase::kLineUp;
  const double error =
      HeadingError(heading, std::atan2(direction.y, direction.x), /*either_end=*/true);
  if (std::abs(error) > p.kick_align_angle) return KickPhase::kTurn;
  return KickPhase::kPush;
}

WheelCommand KickBall(const TeamView& view, int robot, Vec2 ball, Vec2 target,
                      const SkillParams& p) {
  const BodyState& self = view.us[robot];
  const Vec2 u = KickDirection(view, ball, target, p);
  const Vec2 n{-u.y, u.x};  // left of the kick line
  const Vec2 rel = self.pos - ball;
  const double along = rel.Dot(u);
  const double lateral = u.Cross(rel);
  const double side = lateral >= 0.0 ? 1.0 : -1.0;
  const double margin = RobotWallMargin(view);
  switch (KickPhaseFor(self.pos, self.heading, ball, u, p)) {
    case KickPhase::kGoRound: {
      // Level with or ahead of the ball: first beside it, then beside the lining-up
      // point, never through it.
      const Vec2 beside = ball + n * (side * p.kick_clearance);
      const Vec2 waypoint = along > 0.0 ? beside : beside - u * p.kick_behind_distance;
      return DriveTowards(view, robot, ClampToField(*view.field, waypoint, margin),
                          p.max_speed, p);
    }
    case KickPhase::kLineUp: {
      // Aim further back the further off the line, so the robot joins the line from
      // behind instead of cutting across it next to the ball.
      const Vec2 aim = ball - u * (p.kick_behind_distance + std::abs(lateral));
      return GoToPoint(view, robot, ClampToField(*view.field, aim, margin), p);
    }
    case KickPhase::kTurn:
      return TurnToHeading(view, robot, std::atan2(u.y, u.x), p, /*either_end=*/true);
    case KickPhase::kPush:
      return DriveTowards(view, robot, ball + u * p.kick_push_through, p.kick_speed, p);
  }
  return {};
}

WheelCommand KickTowards(const TeamView& view, int robot, Vec2 target,
                         const SkillParams& p) {
  return KickBall(view, robot, PredictInterception(view, robot, p).point, target, p);
}

}  // namespace pitchlab
