#include "engine/floor_scene.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/box2d_profiling.h"

namespace pitchlab {
namespace {

// The scene's constants (m, kg, s), as the reference floor has them.
constexpr float kHalfLength = 1.10f;
constexpr float kHalfWidth = 0.90f;
constexpr float kGoalHalf = 0.20f;
constexpr float kGoalDepth = 0.15f;
constexpr float kCorner = 0.07f;
constexpr float kRobotHalf = 0.0375f;
constexpr float kRobotMass = 0.5f;
constexpr float kBallRadius = 0.02135f;
constexpr float kBallMass = 0.046f;
constexpr float kWheelBase = 0.065f;
constexpr float kWheelA = 2.0f, kWheelB = 1.6f;  // top wheel speed (m/s)
constexpr float kAccelA = 5.0f, kAccelB = 3.0f;  // forward traction (m/s^2)
constexpr float kMaxAlpha = 80.0f;               // yaw acceleration (rad/s^2)
constexpr float kLateralGrip = 0.8f * 9.81f;     // (m/s^2)
constexpr float kPi = 3.14159265358979f;
constexpr int kHz = 60;

// SplitMix64 as a stream (the reference's kick-off jitter; exact on every platform).
struct JitterStream {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float Uniform(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(Next() >> 40) * (1.0f / 16777216.0f);
  }
};

float WrapAngleF(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

class FloorMatch {
 public:
  explicit FloorMatch(std::uint64_t seed) : jitter_{seed} {
    world_.SetContinuousPhysics(true);
    BuildField();
    BuildBodies();
    KickOff();
  }

  void Step() {
    for (int i = 0; i < 10; ++i) Drive(i);
    world_.Step(dt_, 8, 3);
    RefereeAfterStep();
  }

  FloorResult Result(std::int64_t steps) const {
    FloorResult r;
    r.steps = steps;
    r.goals_a = goals_a_;
    r.goals_b = goals_b_;
    r.free_balls = free_balls_;
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](float f) {
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      for (int k = 0; k < 4; ++k) {
        h ^= (u >> (8 * k)) & 0xffu;
        h *= 1099511628211ull;
      }
    };
    auto body = [&mix](const b2Body* b) {
      mix(b->GetPosition().x);
      mix(b->GetPosition().y);
      mix(b->GetAngle());
      mix(b->GetLinearVelocity().x);
      mix(b->GetLinearVelocity().y);
      mix(b->GetAngularVelocity());
    };
    body(ball_);
    for (const b2Body* robot : robots_) body(robot);
    mix(static_cast<float>(goals_a_));
    mix(static_cast<float>(goals_b_));
    r.hash = h;
    return r;
  }

 private:
  void BuildField() {
    b2BodyDef def;
    b2Body* ground = world_.CreateBody(&def);
    const float L = kHalfLength, W = kHalfWidth, G = kGoalHalf, D = kGoalDepth,
                C = kCorner;
    // Clockwise, so the one-sided chain's normals face into the field.
    const b2Vec2 v[16] = {{-L + C, W},  {L - C, W},   {L, W - C},   {L, G},
                          {L + D, G},   {L + D, -G},  {L, -G},      {L, -W + C},
                          {L - C, -W},  {-L + C, -W}, {-L, -W + C}, {-L, -G},
                          {-L - D, -G}, {-L - D, G},  {-L, G},      {-L, W - C}};
    b2ChainShape chain;
    chain.CreateLoop(v, 16);
    b2FixtureDef fixture;
    fixture.shape = &chain;
    fixture.friction = 0.3f;
    fixture.restitution = 0.5f;
    fixture.restitutionThreshold = 0.1f;
    ground->CreateFixture(&fixture);
  }

  void BuildBodies() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.linearDamping = 0.5f;  // rolling resistance
    def.angularDamping = 2.0f;
    ball_ = world_.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = kBallRadius;
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = kBallMass / (kPi * kBallRadius * kBallRadius);
    fixture.friction = 0.1f;
    fixture.restitution = 0.6f;
    fixture.restitutionThreshold = 0.1f;
    ball_->CreateFixture(&fixture);

    b2PolygonShape box;
    box.SetAsBox(kRobotHalf, kRobotHalf);
    for (b2Body*& robot : robots_) {
      b2BodyDef robot_def;
      robot_def.type = b2_dynamicBody;
      robot_def.angularDamping = 0.0f;
      robot = world_.CreateBody(&robot_def);
      b2FixtureDef robot_fixture;
      robot_fixture.shape = &box;
      robot_fixture.density = kRobotMass / (4 * kRobotHalf * kRobotHalf);
      robot_fixture.friction = 0.2f;
      robot_fixture.restitution = 0.2f;
      robot->CreateFixture(&robot_fixture);
    }
  }

  void KickOff() {
    static constexpr float kX[5] = {-kHalfLength + 0.08f, -0.30f, -0.30f, -0.70f, -0.15f};
    static constexpr float kY[5] = {0.0f, 0.20f, -0.20f, 0.0f, 0.0f};
    for (int i = 0; i < 10; ++i) {
      const float side = i < 5 ? 1.0f : -1.0f;
      const int k = i % 5;
      const float x = side * kX[k] + jitter_.Uniform(-0.02f, 0.02f);
      const float y = kY[k] + jitter_.Uniform(-0.02f, 0.02f);
      const float a = (i < 5 ? 0.0f : kPi) + jitter_.Uniform(-0.1f, 0.1f);
      robots_[i]->SetTransform(b2Vec2(x, y), a);
      robots_[i]->SetLinearVelocity(b2Vec2(0, 0));
      robots_[i]->SetAngularVelocity(0);
      robots_[i]->SetAwake(true);
    }
    // The reference draws the ball's y before its x (GCC evaluates the two arguments of
    // its b2Vec2(uniform(), uniform()) right to left); so does this, to stay the scene.
    const float by = jitter_.Uniform(-0.01f, 0.01f);
    const float bx = jitter_.Uniform(-0.01f, 0.01f);
    ball_->SetTransform(b2Vec2(bx, by), 0);
    ball_->SetLinearVelocity(b2Vec2(0, 0));
    ball_->SetAngularVelocity(0);
    ball_->SetAwake(true);
    slow_ball_steps_ = 0;
  }

  // Robot i's target: the keeper tracks the ball on its line, robot 3 sits between ball
  // and own goal, and of robots 1, 2 and 4 the one nearest the ball gets behind it and
  // pushes it goalwards while the other two hold support spots.
  b2Vec2 Target(int i) const {
    const float s = i < 5 ? 1.0f : -1.0f;  // attacking direction
    const b2Vec2 b = ball_->GetPosition();
    const int k = i % 5, base = i - k;
    if (k == 0)
      return b2Vec2(-s * (kHalfLength - 0.08f), std::clamp(b.y, -kGoalHalf, kGoalHalf));
    if (k == 3) return b2Vec2(0.6f * (-s * kHalfLength) + 0.4f * b.x, 0.4f * b.y);
    int chaser = base + 1;
    for (int j : {base + 2, base + 4}) {
      if (b2DistanceSquared(robots_[j]->GetPosition(), b) <
          b2DistanceSquared(robots_[chaser]->GetPosition(), b)) {
        chaser = j;
      }
    }
    if (i != chaser) {
      const float side = k == 1 ? 1.0f : -1.0f;
      return b2Vec2(
          std::clamp(b.x - s * 0.25f, -kHalfLength + 0.1f, kHalfLength - 0.1f),
          std::clamp(b.y + side * 0.30f, -kHalfWidth + 0.1f, kHalfWidth - 0.1f));
    }
    b2Vec2 u = b2Vec2(s * kHalfLength, 0.0f) - b;
    u.Normalize();
    const b2Vec2 rel = robots_[i]->GetPosition() - b;
    const float along = b2Dot(rel, u);
    const float across = std::fabs(b2Cross(rel, u));
    const b2Vec2 behind_raw = b - (kBallRadius + kRobotHalf + 0.03f) * u;
    const float mx = kHalfLength - kRobotHalf - 0.01f,
                my = kHalfWidth - kRobotHalf - 0.01f;
    const b2Vec2 behind(std::clamp(behind_raw.x, -mx, mx),
                        std::clamp(behind_raw.y, -my, my));
    const bool at_behind =
        b2DistanceSquared(robots_[i]->GetPosition(), behind) < 0.02f * 0.02f;
    if (along < -0.02f && (across < 0.03f || at_behind))
      return b + 0.15f * u;  // push through
    return behind;
  }

  // Wheel speeds to the target, then impulses that make the body move like a
  // two-wheeled robot.
  void Drive(int i) {
    b2Body* r = robots_[i];
    const b2Vec2 p = r->GetPosition();
    const b2Rot q = r->GetTransform().q;
    const b2Vec2 e = Target(i) - p;
    const float dist = e.Length();
    const float v_max = i < 5 ? kWheelA : kWheelB;
    float v = 0.0f, w = 0.0f;
    if (dist > 0.005f) {
      float a = WrapAngleF(std::atan2(e.y, e.x) - r->GetAngle());
      float dir = 1.0f;
      if (a > 0.5f * kPi) {
        a -= kPi;
        dir = -1.0f;
      } else if (a < -0.5f * kPi) {
        a += kPi;
        dir = -1.0f;
      }
      v = dir * std::min(v_max, 4.0f * dist) * std::max(0.0f, std::cos(a));
      w = 8.0f * a;
    }
    float vl = v - 0.5f * w * kWheelBase, vr = v + 0.5f * w * kWheelBase;
    const float m = std::max(std::fabs(vl), std::fabs(vr));
    if (m > v_max) {
      vl *= v_max / m;
      vr *= v_max / m;
    }
    const float v_target = 0.5f * (vl + vr), w_target = (vr - vl) / kWheelBase;
    const b2Vec2 fwd(q.c, q.s), lat(-q.s, q.c);
    const b2Vec2 vel = r->GetLinearVelocity();
    const float a_max = i < 5 ? kAccelA : kAccelB;
    const float dv_fwd =
        std::clamp(v_target - b2Dot(vel, fwd), -a_max * dt_, a_max * dt_);
    const float dv_lat =
        std::clamp(-b2Dot(vel, lat), -kLateralGrip * dt_, kLateralGrip * dt_);
    const float dw =
        std::clamp(w_target - r->GetAngularVelocity(), -kMaxAlpha * dt_, kMaxAlpha * dt_);
    const float mass = r->GetMass();
    r->ApplyLinearImpulseToCenter(mass * (dv_fwd * fwd + dv_lat * lat), true);
    r->ApplyAngularImpulse(r->GetInertia() * dw, true);
  }

  void RefereeAfterStep() {
    const b2Vec2 b = ball_->GetPosition();
    if (b.x > kHalfLength + kBallRadius) {
      ++goals_a_;
      KickOff();
      return;
    }
    if (b.x < -kHalfLength - kBallRadius) {
      ++goals_b_;
      KickOff();
      return;
    }
    const bool slow = ball_->GetLinearVelocity().LengthSquared() < 0.05f * 0.05f;
    slow_ball_steps_ = slow ? slow_ball_steps_ + 1 : 0;
    if (slow_ball_steps_ > 5 * kHz) {
      ++free_balls_;
      KickOff();
    }
  }

  b2World world_{b2Vec2(0.0f, 0.0f)};
  b2Body* ball_ = nullptr;
  b2Body* robots_[10] = {};
  JitterStream jitter_;
  float dt_ = 1.0f / static_cast<float>(kHz);
  int goals_a_ = 0, goals_b_ = 0, free_balls_ = 0;
  int slow_ball_steps_ = 0;
};

}  // namespace

FloorResult RunFloorMatch(double seconds, std::uint64_t seed) {
  const bool was = Box2dProfiling();
  SetBox2dProfiling(true);
  const std::int64_t steps = std::lround(seconds * kHz);
  FloorResult result;
  {
    FloorMatch match(seed);
    for (std::int64_t s = 0; s < steps; ++s) match.Step();
    result = match.Result(steps);
  }
  SetBox2dProfiling(was);
  return result;
}

}  // namespace pitchlab
