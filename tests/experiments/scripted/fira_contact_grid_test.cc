// The official goalkeeper-contact test (engine/referee/fira_areas.h) against the physics:
// a grid of attackers driving into the goalkeeper from five directions at three keeper
// headings, each played as a scenario under referee.profile = fira. With pitchlab's
// default 7.5 cm robots every push is called, on a tick where the bodies are within
// 4 mm of touching (the official 7.87 cm squares are a little larger than the bodies);
// an attacker passing 5 cm clear of the keeper is not. With FIRASim's 10 cm robots
// (physics = firasim) the official squares cannot reach each other while the bodies
// stand apart, so the rule never fires -- as on FIRA's platform, whose referee keeps
// the 7.87 cm constant.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/referee/fira_areas.h"
#include "engine/replay_calls.h"
#include "experiments/scripted/scenario_run.h"

namespace pitchlab {
namespace {

constexpr double kDeg = kPi / 180.0;
const Vec2 kKeeper{1.04, 0.0};  // the away goalkeeper, in its goal area

// A scenario: the attacker (home 1) `distance` from the keeper in direction `from_deg`
// (0 = straight up the field towards the goal), offset sideways by `offset`, driving at
// 0.6 m/s along the line to the keeper; the keeper turned by `keeper_deg`; the ball still
// in away's penalty area away from both.
std::string Grid(double from_deg, double keeper_deg, double offset,
                 const std::string& physics) {
  const double a = (180.0 + from_deg) * kDeg;  // from the keeper to the attacker
  const Vec2 dir{std::cos(a), std::sin(a)};
  const Vec2 side{-dir.y, dir.x};
  const Vec2 p = kKeeper + dir * 0.16 + side * offset;
  const double heading = a + kPi;  // facing the keeper
  std::string s =
      "seconds = 1.0\nkickoff = \"none\"\n[match]\nreferee.profile = \"fira\"\n";
  if (!physics.empty()) s += "physics = \"" + physics + "\"\n";
  s += "[ball]\npos = [0.8, -0.3]\n";
  const double park[5][2] = {{-1.05, 0}, {0, 0}, {-0.45, 0.6}, {-0.6, 0.6}, {-0.3, -0.6}};
  for (int r = 0; r < 5; ++r) {
    const Vec2 q = r == 1 ? p : Vec2{park[r][0], park[r][1]};
    s += "[[home]]\npos = [" + std::to_string(q.x) + ", " + std::to_string(q.y) +
         "]\nheading = " + std::to_string(r == 1 ? heading : 0.0) +
         "\nwheels = " + (r == 1 ? "[0.6, 0.6]" : "[0.0, 0.0]") + "\n";
  }
  const double away[5][2] = {
      {1.04, 0}, {0.3, 0.6}, {0.45, 0.6}, {0.3, -0.6}, {0.45, -0.6}};
  for (int r = 0; r < 5; ++r) {
    s += "[[away]]\npos = [" + std::to_string(away[r][0]) + ", " +
         std::to_string(away[r][1]) +
         "]\nheading = " + std::to_string(r == 0 ? keeper_deg * kDeg : kPi) + "\n";
  }
  return s;
}

struct Contact {
  bool called = false;
  bool bodies_near = false;  // at the call, the bodies within 4 mm of touching
  bool bodies_met = false;   // at some tick the bodies within 4 mm of touching
};

Contact Play(const std::string& text) {
  const ScenarioFile f = ParseScenarioFile(text, "grid.toml");
  const ScenarioOutcome out = RunScenario(f);
  Contact c;
  const double near = f.match.robot.size + 0.008;
  for (const TickRecord& t : out.replay.ticks) {
    BodyState keeper, attacker;
    keeper.pos = t.robot_pos[kAway][0];
    keeper.heading = t.robot_heading[kAway][0];
    attacker.pos = t.robot_pos[kHome][1];
    attacker.heading = t.robot_heading[kHome][1];
    if (FiraSquaresTouch(keeper, attacker, near)) c.bodies_met = true;
  }
  for (const CallEntry& e : CallsOf(out.replay)) {
    if (e.rule != CallRule::kGoalkeeperContact) continue;
    c.called = true;
    const TickRecord& t = out.replay.ticks[static_cast<std::size_t>(e.tick - 1)];
    BodyState keeper, attacker;
    keeper.pos = t.robot_pos[kAway][0];
    keeper.heading = t.robot_heading[kAway][0];
    attacker.pos = t.robot_pos[kHome][1];
    attacker.heading = t.robot_heading[kHome][1];
    c.bodies_near = FiraSquaresTouch(keeper, attacker, near);
    break;
  }
  return c;
}

TEST(FiraContactGrid, EveryPushIsCalledAtTheBodiesContact) {
  for (const double from : {-60.0, -30.0, 0.0, 30.0, 60.0}) {
    for (const double keeper : {0.0, 30.0, 45.0}) {
      const Contact c = Play(Grid(from, keeper, 0.0, ""));
      EXPECT_TRUE(c.called) << "from " << from << " keeper " << keeper;
      EXPECT_TRUE(c.bodies_near) << "from " << from << " keeper " << keeper;
    }
  }
}

TEST(FiraContactGrid, AnAttackerPassingClearIsNotCalled) {
  // Offset sideways by the bodies' width plus 5 cm: it drives past the keeper.
  for (const double from : {-30.0, 0.0, 30.0}) {
    const Contact c = Play(Grid(from, 0.0, 0.075 + 0.05, ""));
    EXPECT_FALSE(c.bodies_met) << "from " << from;
    EXPECT_FALSE(c.called) << "from " << from;
  }
}

TEST(FiraContactGrid, FiraSimsLargerRobotsNeverTouchByTheOfficialSquares) {
  for (const double from : {-60.0, 0.0, 60.0}) {
    for (const double keeper : {0.0, 45.0}) {
      const Contact c = Play(Grid(from, keeper, 0.0, "firasim"));
      EXPECT_TRUE(c.bodies_met) << "from " << from << " keeper " << keeper;  // they push
      EXPECT_FALSE(c.called) << "from " << from << " keeper " << keeper;
    }
  }
}

}  // namespace
}  // namespace pitchlab
