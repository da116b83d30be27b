// Plays single-body response stages in FIRASim's own ODE world and prints the curves, one
// row per 16 ms frame (tools/firasim_curves/README.md says how it is built and run).
//
// Built against FIRASim's own physics classes (src/physics/*.cpp: PWorld, PBall, PBox,
// PCylinder, PFixedBox, PGround, PObject) and its robot (src/robot.cpp: CRobot, two
// AMotor-driven wheels and two caster balls), with stand-ins for its Qt/OpenGL/VarTypes
// headers. What SSLWorld (src/sslworld.cpp, which needs Qt, protobuf and sockets) adds
// around them is rewritten here: the contact surfaces it creates, its two contact
// callbacks, the ball's extra friction force and the order of one frame. Nothing of
// FIRASim's code is copied into this file.
//
// Output: on stdout `# ...` lines (ODE's own settings, what the stages found) and the
// `stage,t,value` rows; on stderr the table's figures computed from the curves.

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "physics/pball.h"
#include "physics/pfixedbox.h"
#include "physics/pground.h"
#include "physics/pworld.h"
#include "robot.h"

namespace {

// ---- FIRASim's default configuration (8933c09) ----------------------------------------
// Top-level values: src/configwidget.cpp's ADD_VALUE defaults (no ~/.grsim.xml).
constexpr double kBallRadius = 0.0215;   // Geometry/Ball/Radius
constexpr double kBallMass = 0.043;      // Physics/Ball/Ball mass
constexpr double kBallFriction = 0.05;   // Physics/Ball/Ball-ground friction
constexpr double kBallBounce = 0.5;      // Physics/Ball/Ball-ground bounce factor
constexpr double kBallBounceVel = 0.1;   // Physics/Ball/Ball-ground bounce min velocity
constexpr double kCfgGravity = 9.8;      // Physics/World/Gravity (ball friction force)
constexpr double kFrame = 0.016;         // Physics/World/ODE time step (SyncWithGL off)
constexpr double kWallThickness = 0.05;  // Division B Wall thickness
constexpr double kWallHeight = 0.4;      // SSLWorld's walls: siz_z, centred at z = 0
// SSLWorld's constructor: PWorld(0.05, 9.81f, ...); its step: 5 x p->step(dt * 0.2).
constexpr float kWorldGravity = 9.81f;
constexpr int kSubSteps = 5;

// The default team "Parsian" (ConfigWidget's BlueTeam/YellowTeam default):
// config/Parsian.ini, read by ConfigWidget::loadRobotSettings (its code defaults where a
// key is missing).
RobotSettings ParsianSettings() {
  RobotSettings s;
  s.RobotCenterFromKicker = 0.05;  // Geometery/CenterFromKicker
  s.RobotRadius = 0.05;            // Geometery/Radius
  s.RobotHeight = 0.04;            // Geometery/Height
  s.BottomHeight = 0.00;           // Geometery/RobotBottomZValue
  s.WheelRadius = 0.02;            // Geometery/WheelRadius
  s.WheelThickness = 0.005;        // Geometery/WheelThickness
  s.Wheel1Angle = 90;              // Geometery/Wheel1Angle
  s.Wheel2Angle = 270;             // Geometery/Wheel2Angle
  s.BallRadius = 0.01;             // Geometery/BallRadius (the casters)
  s.BallMass = 0.001;              // Geometery/BallMass
  // Physics/BodyMass and Physics/WheelMass: the .ini spells them Bodymass and Wheelmass;
  // whether Qt matches them or falls back to the code defaults, the values are 2 and 0.2.
  s.BodyMass = 2;
  s.WheelMass = 0.2;
  s.WheelTangentFriction = 0.8;        // Physics/WheelTangentFriction
  s.WheelPerpendicularFriction = 1.0;  // Physics/WheelPerpendicularFriction
  s.Wheel_Motor_FMax = 0.2;            // Physics/WheelMotorMaximumApplyingTorque
  return s;
}

// ---- The world ------------------------------------------------------------------------

// SSLWorld's fric(): -1 means no limit.
double Friction(double f) { return f + 1 < 0.001 ? dInfinity : f; }

ConfigWidget* g_cfg = nullptr;

// SSLWorld's wheel (and caster) contact: friction mu along the body's own z axis (a
// wheel's axle, a caster's hinge: "perpendicular"), mu2 across it ("tangent"), soft CFM.
bool WheelContact(dGeomID o1, dGeomID o2, PSurface* s, int /*robots*/) {
  dGeomID wheel = nullptr;
  if (o1 == s->id1 && o2 == s->id2) wheel = o1;
  if (o1 == s->id2 && o2 == s->id1) wheel = o2;
  if (wheel == nullptr) return false;
  const dReal* r = dBodyGetRotation(dGeomGetBody(wheel));
  const dReal ax = r[2], ay = r[6];  // the body's z axis in world coordinates
  const dReal l = std::sqrt(ax * ax + ay * ay);
  s->surface.mode = dContactFDir1 | dContactMu2 | dContactApprox1 | dContactSoftCFM;
  s->surface.mu = Friction(g_cfg->robotSettings.WheelPerpendicularFriction);
  s->surface.mu2 = Friction(g_cfg->robotSettings.WheelTangentFriction);
  s->surface.soft_cfm = 0.002;
  s->fdir1[0] = ax / l;
  s->fdir1[1] = ay / l;
  s->fdir1[2] = 0;
  s->fdir1[3] = 0;
  s->usefdir1 = true;
  return true;
}

// SSLWorld's ball-ground callback changes the surface only while ball->tag != -1, which
// SSLWorld::step resets to -1 at the end of every frame (PObject starts it at 0; the
// first frame after start-up runs with the ball still in the air). The harness sets tag =
// -1 before every stage, so the ball-ground contact is always the plain bounce surface.
bool BallContact(dGeomID, dGeomID, PSurface*, int) { return true; }

struct Stage {
  ConfigWidget cfg;
  PWorld* p = nullptr;
  PBall* ball = nullptr;
  PGround* ground = nullptr;
  PFixedBox* wall = nullptr;
  CRobot* robot = nullptr;

  // The robot at (rx, ry) heading +x, the ball resting at (bx, by), and a wall along x
  // whose near (-y) face is at y = wall_face when `with_wall`.
  Stage(double rx, double ry, double bx, double by, bool with_wall, double wall_face) {
    cfg.robotSettings = ParsianSettings();
    g_cfg = &cfg;
    p = new PWorld(0.05, kWorldGravity, nullptr, 1);
    ball = new PBall(bx, by, kBallRadius, kBallRadius, kBallMass, 1, 0.7, 0);
    ground = new PGround(0.5, 2.2, 1.8, 1.0, 2.0, 1.0, 0.01, 0);
    p->addObject(ground);
    p->addObject(ball);
    if (with_wall) {
      wall = new PFixedBox(bx, wall_face + kWallThickness / 2, 0.0, 4.0, kWallThickness,
                           kWallHeight, 1, 1, 1);
      p->addObject(wall);
    }
    robot =
        new CRobot(p, ball, &cfg, rx, ry, ROBOT_START_Z(&cfg), 0.4, 0.4, 0.4, 1, 0, 1);
    p->initAllObjects();

    // SSLWorld's surfaces (the ray's left out: it only picks bodies for the GUI).
    PSurface bounce;
    bounce.surface.mode = dContactBounce | dContactApprox1;
    bounce.surface.mu = 1;
    bounce.surface.bounce = kBallBounce;
    bounce.surface.bounce_vel = kBallBounceVel;
    bounce.surface.slip1 = 0;
    PSurface* bg = p->createSurface(ball, ground);
    bg->surface = bounce.surface;
    bg->callback = BallContact;
    if (wall != nullptr) p->createSurface(ball, wall)->surface = bounce.surface;
    PSurface plain;  // PSurface's defaults: Approx1, mu 0.5
    p->createSurface(robot->chassis, ground);
    if (wall != nullptr) p->createSurface(robot->chassis, wall);
    // The robot meets the ball through its dummy box (and its wheels), never its chassis.
    p->createSurface(robot->dummy, ball);
    for (auto* w : robot->wheels) {
      p->createSurface(w->cyl, ball);
      PSurface* wg = p->createSurface(w->cyl, ground);
      wg->surface = plain.surface;
      wg->usefdir1 = true;
      wg->callback = WheelContact;
    }
    for (auto* b : robot->balls) {
      PSurface* cg = p->createSurface(b->pBall, ground);
      cg->surface = plain.surface;
      cg->usefdir1 = true;
      cg->callback = WheelContact;
    }
    ball->tag = -1;
  }

  // One SSLWorld::step(0.016): 5 ODE steps of 3.2 ms, each after the ball's extra
  // friction force (0.05 m g against its velocity, with the torque of that force at its
  // contact), then CRobot::step, which hands the wheel speeds set since the last frame to
  // the motors: a command set before frame k acts from frame k + 1.
  void Frame() {
    for (int k = 0; k < kSubSteps; ++k) {
      const dReal* v = dBodyGetLinearVel(ball->body);
      const dReal speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      dReal f[3] = {0, 0, 0};
      if (speed >= 0.01) {
        const dReal fk = kBallFriction * kBallMass * kCfgGravity;
        for (int i = 0; i < 3; ++i) f[i] = -fk * v[i] / speed;
        dBodyAddTorque(ball->body, -f[1] * kBallRadius, f[0] * kBallRadius, 0);
      }
      dBodyAddForce(ball->body, f[0], f[1], f[2]);
      p->step(kFrame * 0.2);  // SSLWorld's dt * 0.2
    }
    ball->tag = -1;
    robot->step();
  }

  // FIRASim's command packet: wheel_left, wheel_right (rad/s of the wheels), as
  // SSLWorld::recvActions applies them (setSpeed(0, -left), setSpeed(1, right)).
  void Command(double left, double right) {
    robot->setSpeed(0, -left);
    robot->setSpeed(1, right);
  }

  // Every body of the robot moving at (vx, 0) with its wheels rolling at that speed.
  void RobotMoving(double vx) {
    const dBodyID bodies[] = {robot->chassis->body,         robot->dummy->body,
                              robot->wheels[0]->cyl->body,  robot->wheels[1]->cyl->body,
                              robot->balls[0]->pBall->body, robot->balls[1]->pBall->body};
    for (dBodyID b : bodies) {
      dBodySetLinearVel(b, vx, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
    }
    // Rolling along +x is a spin about +y of vx / radius.
    const double w = vx / cfg.robotSettings.WheelRadius;
    dBodySetAngularVel(robot->wheels[0]->cyl->body, 0, w, 0);
    dBodySetAngularVel(robot->wheels[1]->cyl->body, 0, w, 0);
  }

  // The ball rolling at (vx, vy) on the floor: spin (-vy, vx) / radius.
  void BallRolling(double vx, double vy) {
    dBodySetLinearVel(ball->body, vx, vy, 0);
    dBodySetAngularVel(ball->body, -vy / kBallRadius, vx / kBallRadius, 0);
  }

  double RobotSpeed() const {
    const dReal* v = dBodyGetLinearVel(robot->chassis->body);
    return std::hypot(v[0], v[1]);
  }
  double TurnRate() const { return dBodyGetAngularVel(robot->chassis->body)[2]; }
  double BallSpeed() const {
    const dReal* v = dBodyGetLinearVel(ball->body);
    return std::hypot(v[0], v[1]);
  }
  double BallVy() const { return dBodyGetLinearVel(ball->body)[1]; }

  void Settle(double seconds) {
    for (int k = 0; k < std::lround(seconds / kFrame); ++k) Frame();
  }
};

// Frames 0 (t = 0, the start) to the first frame at or after `seconds`.
std::vector<double> Play(Stage& s, double seconds, const std::function<double()>& f) {
  std::vector<double> out{f()};
  const int frames = static_cast<int>(std::ceil(seconds / kFrame - 1e-9));
  for (int k = 0; k < frames; ++k) {
    s.Frame();
    out.push_back(f());
  }
  return out;
}

double At(const std::vector<double>& v, double t) {
  const double k = t / kFrame;
  const std::size_t i = std::min(v.size() - 2, static_cast<std::size_t>(k));
  return v[i] + (v[i + 1] - v[i]) * (k - static_cast<double>(i));
}

double TimeToReach(const std::vector<double>& v, double level) {
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (v[k] >= level) {
      const double f = v[k] > v[k - 1] ? (level - v[k - 1]) / (v[k] - v[k - 1]) : 1.0;
      return (static_cast<double>(k - 1) + std::clamp(f, 0.0, 1.0)) * kFrame;
    }
  }
  return static_cast<double>(v.size() - 1) * kFrame;
}

void Print(const char* stage, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    std::printf("%s,%.3f,%.4f\n", stage, static_cast<double>(k) * kFrame, v[k]);
}

void Figure(const char* name, double value) {
  std::fprintf(stderr, "%s,%.4f\n", name, value);
}

// Settling time before every stage, so the robot has dropped onto its wheels (it starts
// 15 mm above the floor, as in FIRASim) and the ball rests in its contact.
constexpr double kSettle = 1.0;
constexpr double kFar = 20.0;  // where the body a stage does not use is parked

// The file's own header: what it is and every value the stages used.
constexpr const char* kHeader =
    R"(# FIRASim's own response curves, one row per 16 ms frame (t = 0 at the start).
# Measured by tools/firasim_curves/harness.cc (its README.md says how): FIRASim's
# physics classes and robot (commit %s) built against ODE %s, one robot or the
# ball alone on an unbounded floor (a wall only in wall_bounce), the world's frame as
# SSLWorld steps it: 5 ODE steps of 3.2 ms per 16 ms frame, the ball's extra friction
# force before each, and wheel commands handed to the motors at the end of the frame
# (a command given at t = 0 acts from the second frame on).
# Configuration (FIRASim's defaults; the team Parsian, config/Parsian.ini):
#   robot: box %.2f x %.2f x %.2f m (chassis and its fixed dummy, %.2f kg each),
#     two wheels r %.3f m, %.3f m thick, %.1f kg, at %.0f and %.0f deg, AMotor
#     torque <= %.1f N m; two caster balls r %.3f m, %.3f kg, on hinges along x;
#     wheel- and caster-floor friction %.1f along the hinge axis, %.1f across it,
#     soft CFM 0.002
#   ball: r %.4f m, %.3f kg; ball-floor and ball-wall: bounce %.1f (above %.1f m/s),
#     mu 1; extra friction force %.2f m g against its velocity (g = %.1f) while faster
#     than 0.01 m/s; robot-ball (dummy box and wheels): mu 0.5, no bounce
#   wall: box %.2f m thick, %.1f m high centred at z = 0
# Stages (the responses of the physics reference table, reference.csv):
#   step         robot at rest heading +x, both wheels at the full command (%.1f rad/s,
#                a rim speed of %.2f m/s): its speed (m/s), 3 s
#   turn         wheels at -full / +full: its turn rate (rad/s), 1 s
#   roll         the ball rolling (spin v / r) at 1.5 m/s along +x: its speed (m/s), 1.5 s
#   head_on_2.9, head_on_1.0  robot and wheels already at 2.9 (1.0) m/s along +x, its
#                front face %.3f m from a ball at rest: the ball's speed (m/s), 1 s
#   wall_bounce  the ball rolled along +y at a wall 0.3 m away (surface to surface),
#                to meet it at 1.5 m/s: its y-velocity (m/s, signed), 1 s
# Each stage starts after 1 s of settling at rest; its rows run to the first frame at
# or after its length.
)";

void PrintHeader(const char* firasim, const char* ode, double full, double gap) {
  const RobotSettings r = ParsianSettings();
  std::printf(kHeader, firasim, ode, 2 * r.RobotRadius, 2 * r.RobotRadius, r.RobotHeight,
              0.99 * r.BodyMass, r.WheelRadius, r.WheelThickness, r.WheelMass,
              r.Wheel1Angle, r.Wheel2Angle, r.Wheel_Motor_FMax, r.BallRadius, r.BallMass,
              r.WheelPerpendicularFriction, r.WheelTangentFriction, kBallRadius,
              kBallMass, kBallBounce, kBallBounceVel, kBallFriction, kCfgGravity,
              kWallThickness, kWallHeight, full, full * r.WheelRadius, gap);
}

}  // namespace

// harness FIRASIM_COMMIT ODE_VERSION [FULL [GAP]]: the first two are only printed in the
// header; FULL is the full wheel command (rad/s; by default the angular speed whose rim
// speed is pitchlab's max_wheel_speed of 2.9 m/s: FIRASim itself does not limit the
// command), GAP the head-on stages' gap (m; 0.1 by default).
int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: harness FIRASIM_COMMIT ODE_VERSION [FULL [GAP]]\n");
    return 2;
  }
  const RobotSettings rs = ParsianSettings();
  const double full = argc > 3 ? std::atof(argv[3]) : 2.9 / rs.WheelRadius;
  const double gap = argc > 4 ? std::atof(argv[4]) : 0.1;
  std::vector<std::string> notes;
  char line[512];

  std::vector<double> step, turn, roll, head29, head10, wall;
  {
    Stage s(0, 0, kFar, kFar, false, 0);
    std::snprintf(
        line, sizeof line,
        "ODE world: ERP %g, CFM %g (ODE's defaults: PWorld sets "
        "neither), dWorldStep, gravity %.2f m/s^2, hash space, <= 10 contacts a pair",
        static_cast<double>(dWorldGetERP(s.p->world)),
        static_cast<double>(dWorldGetCFM(s.p->world)),
        static_cast<double>(kWorldGravity));
    notes.push_back(line);
    dMass m;
    double total = 0;
    const dBodyID bodies[] = {
        s.robot->chassis->body,         s.robot->dummy->body,
        s.robot->wheels[0]->cyl->body,  s.robot->wheels[1]->cyl->body,
        s.robot->balls[0]->pBall->body, s.robot->balls[1]->pBall->body};
    for (dBodyID b : bodies) {
      dBodyGetMass(b, &m);
      total += m.mass;
    }
    std::snprintf(line, sizeof line, "robot mass, all six bodies: %.4f kg", total);
    notes.push_back(line);
    s.Settle(kSettle);
    s.Command(full, full);
    step = Play(s, 3.0, [&] { return s.RobotSpeed(); });
  }
  {
    Stage s(0, 0, kFar, kFar, false, 0);
    s.Settle(kSettle);
    s.Command(-full, full);
    turn = Play(s, 1.0, [&] { return s.TurnRate(); });
  }
  {
    Stage s(-kFar, -kFar, 0, 0, false, 0);
    s.Settle(kSettle);
    s.BallRolling(1.5, 0);
    roll = Play(s, 1.5, [&] { return s.BallSpeed(); });
  }
  for (const double v : {2.9, 1.0}) {
    const double front = rs.RobotRadius;  // half the box
    Stage s(0, 0, front + gap + kBallRadius, 0, false, 0);
    s.Settle(kSettle);
    // Commanded to v long enough ago that the motors already have it.
    const double w = v / rs.WheelRadius;
    s.Command(w, w);
    s.robot->step();
    s.RobotMoving(v);
    dReal rx, ry;
    s.robot->getXY(rx, ry);
    const dReal* b = dBodyGetPosition(s.ball->body);
    std::snprintf(line, sizeof line,
                  "head_on_%.1f: wheels at %.1f rad/s, gap after settling %.4f m", v, w,
                  b[0] - kBallRadius - (rx + front));
    notes.push_back(line);
    (v == 2.9 ? head29 : head10) = Play(s, 1.0, [&] { return s.BallSpeed(); });
  }
  {
    // The start speed that meets the wall at 1.5 m/s after 0.3 m at the roll stage's
    // deceleration.
    const double decel = At(roll, 0.2) - At(roll, 1.2);
    const double start = std::sqrt(1.5 * 1.5 + 2.0 * decel * 0.3);
    Stage s(-kFar, -kFar, 0, 0, true, kBallRadius + 0.3);
    s.Settle(kSettle);
    s.BallRolling(0, start);
    wall = Play(s, 1.0, [&] { return s.BallVy(); });
    std::snprintf(line, sizeof line,
                  "wall_bounce: start speed %.4f m/s = sqrt(1.5^2 + 2 * %.4f * 0.3)",
                  start, decel);
    notes.push_back(line);
  }

  PrintHeader(argv[1], argv[2], full, gap);
  std::printf("# ODE: %s\n", dGetConfiguration());
  for (const std::string& n : notes) std::printf("# %s\n", n.c_str());
  std::printf("stage,t,value\n");
  Print("step", step);
  Print("turn", turn);
  Print("roll", roll);
  Print("head_on_2.9", head29);
  Print("head_on_1.0", head10);
  Print("wall_bounce", wall);

  Figure("top_speed", At(step, 3.0));
  Figure("time_to_63pct_speed", TimeToReach(step, 0.632 * At(step, 3.0)));
  Figure("top_turn_rate", At(turn, 1.0));
  Figure("time_to_63pct_turn_rate", TimeToReach(turn, 0.632 * At(turn, 1.0)));
  Figure("ball_deceleration", At(roll, 0.2) - At(roll, 1.2));
  Figure("head_on_ratio_2.9", *std::max_element(head29.begin(), head29.end()) / 2.9);
  Figure("head_on_ratio_1.0", *std::max_element(head10.begin(), head10.end()) / 1.0);
  std::size_t k = 1;
  while (k < wall.size() && wall[k] > 0.0) ++k;
  if (k < wall.size()) {
    const double before = wall[k - 1];
    std::vector<double> speed(wall.size());
    for (std::size_t i = 0; i < wall.size(); ++i) speed[i] = std::abs(wall[i]);
    Figure("wall_bounce_kept", -wall[k] / before);
    Figure("speed_kept_0.2s_after_bounce",
           At(speed, static_cast<double>(k) * kFrame + 0.2) / before);
  }
  return 0;
}
