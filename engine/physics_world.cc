#include "engine/physics_world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

namespace pitchlab {
namespace {

constexpr float U(double metres) { return static_cast<float>(metres * kUnitsPerMeter); }
inline b2Vec2 ToB2(Vec2 p) { return {U(p.x), U(p.y)}; }
inline Vec2 FromB2(const b2Vec2& v) {
  return {static_cast<double>(v.x) / kUnitsPerMeter,
          static_cast<double>(v.y) / kUnitsPerMeter};
}

// Body tags stored in b2BodyUserData::pointer.
constexpr std::uintptr_t kTagStatic = 0;
constexpr std::uintptr_t kTagBall = 1;
constexpr std::uintptr_t RobotTag(int team, int r) {
  return 2 + team * kRobotsPerTeam + r;
}
inline int TagTeam(std::uintptr_t tag) {
  return static_cast<int>(tag - 2) / kRobotsPerTeam;
}
inline int TagRobot(std::uintptr_t tag) {
  return static_cast<int>(tag - 2) % kRobotsPerTeam;
}

// Solid blocks behind the walls: thick enough that nothing fast can cross them.
constexpr double kBlock = 0.30;  // (m)

void AddBox(b2Body* body, double x0, double y0, double x1, double y1,
            const b2FixtureDef& def) {
  b2PolygonShape shape;
  shape.SetAsBox(U(0.5 * (x1 - x0)), U(0.5 * (y1 - y0)),
                 b2Vec2(U(0.5 * (x0 + x1)), U(0.5 * (y0 + y1))), 0.0f);
  b2FixtureDef d = def;
  d.shape = &shape;
  body->CreateFixture(&d);
}

// Ball-robot contacts get `restitution` (BallParams::robot_restitution).
class BallRobotBounce : public b2ContactListener {
 public:
  explicit BallRobotBounce(float restitution) : restitution_(restitution) {}
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    const std::uintptr_t a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    const std::uintptr_t b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    if ((a == kTagBall && b >= 2) || (b == kTagBall && a >= 2))
      contact->SetRestitution(restitution_);
  }

 private:
  float restitution_;
};

double PointSegmentDistance(Vec2 p, const WallSegment& s) {
  const Vec2 ab = s.b - s.a;
  const double len2 = ab.SquaredNorm();
  double t = len2 > 0.0 ? (p - s.a).Dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return Distance(p, s.a + ab * t);
}

}  // namespace

std::vector<WallSegment> FieldBoundary(const FieldGeometry& f) {
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoalWidth();
  const double c = f.corner_triangle, d = f.goal_depth;
  // Counter-clockwise from the bottom wall, right of the centre.
  const std::vector<Vec2> pts = {
      {hl - c, -hw},  {hl, -hw + c}, {hl, -hg},      {hl + d, -hg},
      {hl + d, hg},   {hl, hg},      {hl, hw - c},   {hl - c, hw},
      {-hl + c, hw},  {-hl, hw - c}, {-hl, hg},      {-hl - d, hg},
      {-hl - d, -hg}, {-hl, -hg},    {-hl, -hw + c}, {-hl + c, -hw}};
  std::vector<WallSegment> segs;
  for (std::size_t i = 0; i < pts.size(); ++i)
    segs.push_back({pts[i], pts[(i + 1) % pts.size()]});
  return segs;
}

PhysicsWorld::PhysicsWorld(const MatchConfig& config)
    : config_(config), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  world_->SetAllowSleeping(true);       // robots at rest sleep: see the header
  world_->SetContinuousPhysics(false);  // see the header: sub-steps prevent tunnelling
  world_->SetSubStepping(false);
  walls_ = FieldBoundary(config.field);

  const FieldGeometry& f = config.field;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoalWidth();
  const double d = f.goal_depth;

  b2BodyDef ground_def;
  ground_def.type = b2_staticBody;
  ground_def.userData.pointer = kTagStatic;
  b2Body* ground = world_->CreateBody(&ground_def);
  b2FixtureDef wall;
  wall.friction = static_cast<float>(config.robot.friction);
  wall.restitution = 0.0f;  // the ball's restitution decides (Box2D mixes by max)
  wall.restitutionThreshold = U(0.05);
  const double outer_x = hl + d + kBlock;
  AddBox(ground, -outer_x, hw, outer_x, hw + kBlock, wall);    // top wall
  AddBox(ground, -outer_x, -hw - kBlock, outer_x, -hw, wall);  // bottom wall
  for (int s : {-1, 1}) {
    const double x_line = s * hl, x_back = s * (hl + d), x_out = s * outer_x;
    AddBox(ground, std::min(x_line, x_out), hg, std::max(x_line, x_out), hw, wall);
    AddBox(ground, std::min(x_line, x_out), -hw, std::max(x_line, x_out), -hg, wall);
    AddBox(ground, std::min(x_back, x_out), -hg, std::max(x_back, x_out), hg, wall);
    for (int t : {-1, 1}) {  // corner triangles
      b2Vec2 v[3] = {b2Vec2(U(s * hl), U(t * hw)),
                     b2Vec2(U(s * (hl - f.corner_triangle)), U(t * hw)),
                     b2Vec2(U(s * hl), U(t * (hw - f.corner_triangle)))};
      b2PolygonShape tri;
      tri.Set(v, 3);
      b2FixtureDef td = wall;
      td.shape = &tri;
      ground->CreateFixture(&td);
    }
  }

  const RobotParams& rp = config.robot;
  const double half = 0.5 * rp.size;
  robot_inertia_ = rp.inertia > 0.0 ? rp.inertia : rp.mass * rp.size * rp.size / 6.0;
  robot_bound_radius_ = half * std::sqrt(2.0);
  b2PolygonShape robot_shape;
  robot_shape.SetAsBox(U(half), U(half));
  b2FixtureDef robot_fixture;
  robot_fixture.shape = &robot_shape;
  robot_fixture.density = static_cast<float>(rp.mass / (U(rp.size) * U(rp.size)));
  robot_fixture.friction = static_cast<float>(rp.friction);
  robot_fixture.restitution = static_cast<float>(rp.restitution);
  robot_fixture.restitutionThreshold = U(0.05);
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.userData.pointer = RobotTag(t, r);
      bd.position = b2Vec2(U((t == 0 ? -0.2 : 0.2) * (r + 1)), 0.0f);
      robots_[t][r] = world_->CreateBody(&bd);
      robots_[t][r]->CreateFixture(&robot_fixture);
      if (rp.inertia > 0.0) {  // the body's own, not the uniform square's
        b2MassData md;
        robots_[t][r]->GetMassData(&md);
        md.I = static_cast<float>(rp.inertia * kUnitsPerMeter * kUnitsPerMeter);
        robots_[t][r]->SetMassData(&md);
      }
    }
  }

  const BallParams& bp = config.ball;
  b2CircleShape ball_shape;
  ball_shape.m_radius = U(bp.radius);
  b2FixtureDef ball_fixture;
  ball_fixture.shape = &ball_shape;
  ball_fixture.density =
      static_cast<float>(bp.mass / (kPi * U(bp.radius) * U(bp.radius)));
  ball_fixture.friction = static_cast<float>(bp.friction);
  ball_fixture.restitution = static_cast<float>(bp.restitution);
  ball_fixture.restitutionThreshold = U(0.05);
  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.fixedRotation = true;  // top-down: the ball's spin about z plays no part
  ball_def.userData.pointer = kTagBall;
  ball_ = world_->CreateBody(&ball_def);
  ball_->CreateFixture(&ball_fixture);
  // Box2D mixes restitutions by max: ball-robot contacts get theirs from the listener
  // when it is not the walls' (at the defaults both are 0.6, and no listener runs).
  if (bp.robot_restitution != bp.restitution) {
    ball_robot_bounce_ = std::make_unique<BallRobotBounce>(
        static_cast<float>(std::max(bp.robot_restitution, rp.restitution)));
    world_->SetContactListener(ball_robot_bounce_.get());
  }
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::SetState(const WorldState& s) {
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const BodyState& b = s.robots[t][r];
      b2Body* body = robots_[t][r];
      body->SetTransform(ToB2(b.pos), static_cast<float>(b.heading));
      body->SetLinearVelocity(ToB2(b.vel));
      body->SetAngularVelocity(static_cast<float>(b.angular_vel));
      body->SetAwake(true);
    }
  }
  ball_->SetTransform(ToB2(s.ball.pos), 0.0f);
  ball_->SetLinearVelocity(ToB2(s.ball.vel));
  ball_->SetAwake(true);
  ball_roll_ = s.ball.vel;  // a placed ball rolls (no slip)
}

void PhysicsWorld::ReadState(WorldState& s) const {
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const b2Body* body = robots_[t][r];
      BodyState& b = s.robots[t][r];
      b.pos = FromB2(body->GetPosition());
      b.heading = WrapAngle(static_cast<double>(body->GetAngle()));
      b.vel = FromB2(body->GetLinearVelocity());
      b.angular_vel = static_cast<double>(body->GetAngularVelocity());
    }
  }
  s.ball.pos = FromB2(ball_->GetPosition());
  s.ball.vel = FromB2(ball_->GetLinearVelocity());
}

void PhysicsWorld::ApplyDrive(
    const std::array<std::array<WheelCommand, kRobotsPerTeam>, kTeams>& wheels,
    double h) {
  const RobotParams& rp = config_.robot;
  const double m = rp.mass;
  const double lin_gain = 1.0 - std::exp(-h / rp.linear_tau);
  const double ang_gain = 1.0 - std::exp(-h / rp.angular_tau);
  const double max_drive = rp.traction * m * kGravity * h;        // (N s)
  const double max_lateral = rp.lateral_grip * m * kGravity * h;  // (N s)
  const double max_turn =
      rp.turn_traction * m * kGravity * 0.5 * rp.wheel_track * h;  // (N m s)
  const bool torque_limited = rp.drive == DriveModel::kTorqueLimited;
  const double max_wheel = rp.wheel_force * h;  // (N s) per wheel, torque_limited
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      b2Body* body = robots_[t][r];
      const WheelCommand& w = wheels[t][r];
      // The body's own rotation (Box2D keeps cos and sin of its angle in its transform,
      // as floats): no second sin and cos per robot and sub-step (they were ~3% of a
      // match).
      const b2Rot& q = body->GetTransform().q;
      const Vec2 fwd{static_cast<double>(q.c), static_cast<double>(q.s)};
      const Vec2 left{-fwd.y, fwd.x};
      const Vec2 v = FromB2(body->GetLinearVelocity());
      const double v_fwd = v.Dot(fwd), v_lat = v.Dot(left);
      const double v_cmd = 0.5 * (w.left + w.right);
      const double w_cmd = (w.right - w.left) / rp.wheel_track;
      const double omega = body->GetAngularVelocity();
      // The impulses the motors give this sub-step (RobotParams: Drive model).
      double j_fwd_motor = m * (v_cmd - v_fwd) * lin_gain;
      double j_ang_motor = robot_inertia_ * (w_cmd - omega) * ang_gain;
      if (torque_limited) {
        // What reaches the command at once, split between the wheels and scaled down
        // together until neither pushes harder than its motor can.
        j_fwd_motor = m * (v_cmd - v_fwd);
        j_ang_motor = robot_inertia_ * (w_cmd - omega);
        const double right = 0.5 * j_fwd_motor + j_ang_motor / rp.wheel_track;
        const double left = 0.5 * j_fwd_motor - j_ang_motor / rp.wheel_track;
        const double peak = std::max(std::abs(right), std::abs(left));
        if (peak > max_wheel) {
          j_fwd_motor *= max_wheel / peak;
          j_ang_motor *= max_wheel / peak;
        }
      }
      const double j_fwd = std::clamp(j_fwd_motor, -max_drive, max_drive);
      const double j_lat = std::clamp(-m * v_lat, -max_lateral, max_lateral);
      const Vec2 impulse = fwd * j_fwd + left * j_lat;  // (kg m/s)
      // A robot told to stand still is not woken by its braking impulses (applied while
      // it is awake), so it can fall asleep once at rest (the header: Sleeping).
      const bool wake = w.left != 0.0 || w.right != 0.0;
      body->ApplyLinearImpulseToCenter(ToB2(impulse), wake);
      const double j_ang = std::clamp(j_ang_motor, -max_turn, max_turn);
      // Angular impulse in Box2D units: kg unit^2 / s.
      body->ApplyAngularImpulse(
          static_cast<float>(j_ang * kUnitsPerMeter * kUnitsPerMeter), wake);
    }
  }
}

void PhysicsWorld::ApplyRollingResistance(double h) {
  const BallParams& bp = config_.ball;
  const Vec2 v = FromB2(ball_->GetLinearVelocity());
  if (bp.slide_friction > 0.0) {
    // Spin (BallParams): while the ball slides, friction closes the slip; no rolling
    // resistance then (sliding friction is far the larger).
    const Vec2 slip = v - ball_roll_;
    const double slip_speed = slip.Norm();
    const double dv = bp.slide_friction * kGravity * h;
    if (slip_speed > 1e-9) {
      if (slip_speed <= 3.5 * dv) {  // rolls again within this sub-step
        ball_roll_ = v - slip * (1.0 / 3.5);
      } else {
        const Vec2 dir = slip * (1.0 / slip_speed);
        ball_roll_ = ball_roll_ + dir * (2.5 * dv);
        ball_->SetLinearVelocity(ToB2(v - dir * dv));
        return;
      }
    }
  }
  const Vec2 rolling = bp.slide_friction > 0.0 ? ball_roll_ : v;
  const double speed = rolling.Norm();
  if (speed <= 0.0) return;
  double new_speed = std::max(0.0, speed - bp.rolling_deceleration * h);
  if (new_speed < bp.stop_speed) new_speed = 0.0;
  const Vec2 after = rolling * (new_speed / speed);
  ball_roll_ = after;
  ball_->SetLinearVelocity(ToB2(after));
}

// The longest sub-step (<= h_nominal) in which no approaching pair closes by more than
// its limit: max_closing_per_substep for the ball against a robot or a wall,
// max_robot_closing_per_substep for two robots. Pairs too far apart to meet within
// h_nominal are skipped.
double PhysicsWorld::SafeSubstep(double h_nominal) const {
  const double ball_limit = config_.max_closing_per_substep;
  const double robot_limit = config_.max_robot_closing_per_substep;
  // Fastest approach among the pairs that can meet, per kind of pair (m/s).
  double ball_closing = 0.0, robot_closing = 0.0;
  const double ball_r = config_.ball.radius;
  const Vec2 bp = FromB2(ball_->GetPosition());
  const Vec2 bv = FromB2(ball_->GetLinearVelocity());
  // `bound` >= the pair's closing speed (the sum of both speeds and the spin term): a
  // pair farther apart than it can close plus the limit is skipped without a square
  // root. The 1e-6 margin makes this prefilter skip only pairs the exact test below
  // skips too, so the sub-steps are what they would be without it.
  auto consider = [&](Vec2 pa, Vec2 va, double ra, Vec2 pb, Vec2 vb, double rb,
                      double spin, double bound, double limit, double& max_closing) {
    const Vec2 d = pb - pa;
    const double reach = (ra + rb + bound * h_nominal + limit) * (1.0 + 1e-6);
    if (d.Dot(d) > reach * reach) return;
    const double dist = d.Norm();
    if (dist <= 0.0) return;
    const double closing = -(vb - va).Dot(d) / dist + spin;  // approach speed (m/s)
    if (closing <= 0.0) return;
    const double gap = dist - ra - rb;
    if (gap > closing * h_nominal + limit) return;  // cannot meet within this step
    max_closing = std::max(max_closing, closing);
  };
  std::array<Vec2, kTeams * kRobotsPerTeam> rpos, rvel;
  std::array<double, kTeams * kRobotsPerTeam> rspin, rspeed;
  for (int i = 0; i < kTeams * kRobotsPerTeam; ++i) {
    const b2Body* body = robots_[i / kRobotsPerTeam][i % kRobotsPerTeam];
    rpos[i] = FromB2(body->GetPosition());
    rvel[i] = FromB2(body->GetLinearVelocity());
    rspin[i] = std::abs(body->GetAngularVelocity()) * robot_bound_radius_;
    rspeed[i] = rvel[i].Norm();
  }
  const double speed = bv.Norm();
  for (int i = 0; i < kTeams * kRobotsPerTeam; ++i) {
    consider(bp, bv, ball_r, rpos[i], rvel[i], robot_bound_radius_, rspin[i],
             speed + rspeed[i] + rspin[i], ball_limit, ball_closing);
    for (int j = i + 1; j < kTeams * kRobotsPerTeam; ++j) {
      consider(rpos[i], rvel[i], robot_bound_radius_, rpos[j], rvel[j],
               robot_bound_radius_, rspin[i] + rspin[j],
               rspeed[i] + rspeed[j] + rspin[i] + rspin[j], robot_limit, robot_closing);
    }
  }
  // Ball against the walls and posts: its speed is the approach bound.
  if (speed * h_nominal > ball_limit) {
    double wall_gap = 1e9;
    for (const WallSegment& s : walls_)
      wall_gap = std::min(wall_gap, PointSegmentDistance(bp, s));
    if (wall_gap - ball_r <= speed * h_nominal + ball_limit) {
      ball_closing = std::max(ball_closing, speed);
    }
  }
  // Each kind's longest safe step; with equal limits, min(l / a, l / b) = l / max(a, b)
  // exactly, the one-limit rule of before.
  double h = h_nominal;
  if (ball_closing * h_nominal > ball_limit) h = std::min(h, ball_limit / ball_closing);
  if (robot_closing * h_nominal > robot_limit)
    h = std::min(h, robot_limit / robot_closing);
  return h;
}

void PhysicsWorld::CollectContacts(StepContacts& contacts) const {
  for (b2Contact* c = world_->GetContactList(); c != nullptr; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const std::uintptr_t a = c->GetFixtureA()->GetBody()->GetUserData().pointer;
    const std::uintptr_t b = c->GetFixtureB()->GetBody()->GetUserData().pointer;
    if (a == kTagStatic || b == kTagStatic) continue;
    if (a == kTagBall || b == kTagBall) {
      const std::uintptr_t robot = a == kTagBall ? b : a;
      if (robot >= 2) contacts.ball_touch[TagTeam(robot)] |= 1u << TagRobot(robot);
      continue;
    }
    // Robot-robot: note opponents touching a goalkeeper.
    const int ta = TagTeam(a), tb = TagTeam(b);
    if (ta == tb) continue;
    if (TagRobot(a) == 0) contacts.goalkeeper_contacts[ta] |= 1u << TagRobot(b);
    if (TagRobot(b) == 0) contacts.goalkeeper_contacts[tb] |= 1u << TagRobot(a);
  }
}

int PhysicsWorld::Step(
    const std::array<std::array<WheelCommand, kRobotsPerTeam>, kTeams>& wheels,
    StepContacts& contacts) {
  const double dt = config_.Dt();
  const double h_nominal = dt / config_.substeps;
  const double h_min = dt / config_.max_substeps;
  contacts = {};
  double remaining = dt;
  int steps = 0;
  while (remaining > 1e-12) {
    const double h_safe = std::max(h_min, SafeSubstep(std::min(h_nominal, remaining)));
    // Split what remains of this nominal slice evenly, so no sliver step is left over.
    const double slice = std::min(h_nominal, remaining);
    const int pieces = static_cast<int>(std::ceil(slice / h_safe - 1e-9));
    const double h = slice / std::max(1, pieces);
    ApplyDrive(wheels, h);
    ApplyRollingResistance(h);
    world_->Step(static_cast<float>(h), config_.velocity_iterations,
                 config_.position_iterations);
    CollectContacts(contacts);
    remaining -= h;
    ++steps;
    if (steps >= config_.max_substeps * config_.substeps) break;
  }
  return steps;
}

void PhysicsWorld::StepBox2dOnly(double dt) {
  world_->Step(static_cast<float>(dt), config_.velocity_iterations,
               config_.position_iterations);
}

}  // namespace pitchlab
