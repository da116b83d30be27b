// Scenario measures (experiments/scripted/scenario_measure.h): each stat on a series
// whose answer is known, and the [[measure]] tables' errors naming the key, what was
// wrong and what is allowed.
#include "experiments/scripted/scenario_measure.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/scripted/scenario_file.h"

namespace pitchlab {
namespace {

constexpr double kDt = 0.1;

// A replay whose ball moves along y with `vy` after each tick (the start: `vy0`), and
// whose home robot 2 turns at `w` rad/s.
Replay Series(const std::vector<double>& vy, double w = 0.0) {
  Replay r;
  for (std::size_t k = 0; k < vy.size(); ++k) {
    TickRecord t;
    t.tick = static_cast<std::int64_t>(k + 1);
    t.ball_vel = {0.0, vy[k]};
    t.robot_angular_vel[kHome][2] = w;
    r.ticks.push_back(t);
  }
  return r;
}

TickRecord Start(double vy0) {
  TickRecord t;
  t.ball_vel = {0.0, vy0};
  return t;
}

ScenarioMeasure Ball(MeasureStat stat, MeasureSignal signal = MeasureSignal::kVy) {
  ScenarioMeasure m;
  m.name = "m";
  m.stat = stat;
  m.signal = signal;
  return m;
}

double One(const ScenarioMeasure& m, double vy0, const std::vector<double>& vy,
           double w = 0.0) {
  return MeasureScenario({m}, Start(vy0), Series(vy, w), kDt).at(0).value;
}

TEST(ScenarioMeasure, AtIsLinearBetweenTicksFromTheStart) {
  ScenarioMeasure m = Ball(MeasureStat::kAt);
  m.t = 0.05;  // halfway between the start (1.0) and tick 1 (2.0)
  EXPECT_DOUBLE_EQ(One(m, 1.0, {2.0, 3.0}), 1.5);
  m.t = 0.2;
  EXPECT_DOUBLE_EQ(One(m, 1.0, {2.0, 3.0}), 3.0);
}

TEST(ScenarioMeasure, TimeToFractionOfTheValueAtT) {
  ScenarioMeasure m = Ball(MeasureStat::kTimeToFraction);
  m.fraction = 0.5;
  m.t = 0.4;  // the value at 0.4 s is 4: half of it (2) is reached at 0.2 s
  EXPECT_NEAR(One(m, 0.0, {1.0, 2.0, 3.0, 4.0}), 0.2, 1e-12);
  m.fraction = 0.625;  // 2.5: halfway through the third tick
  EXPECT_NEAR(One(m, 0.0, {1.0, 2.0, 3.0, 4.0}), 0.25, 1e-12);
}

TEST(ScenarioMeasure, DecelerationMaxAndPer) {
  ScenarioMeasure d = Ball(MeasureStat::kDeceleration, MeasureSignal::kSpeed);
  d.from = 0.1;
  d.to = 0.3;
  EXPECT_NEAR(One(d, 2.0, {1.8, 1.6, 1.4}), 2.0, 1e-12);  // 0.4 m/s lost in 0.2 s
  EXPECT_EQ(MeasureScenario({d}, Start(0), Series({0, 0, 0}), kDt)[0].unit, "m/s^2");
  ScenarioMeasure x = Ball(MeasureStat::kMax, MeasureSignal::kSpeed);
  x.per = 2.0;
  const MeasuredFigure f = MeasureScenario({x}, Start(0.5), Series({-3.0, 1.0}), kDt)[0];
  EXPECT_DOUBLE_EQ(f.value, 1.5);  // speed 3, per 2
  EXPECT_EQ(f.unit, "");           // a ratio
}

TEST(ScenarioMeasure, KeptThroughTheFirstReversal) {
  ScenarioMeasure k = Ball(MeasureStat::kKeptAtReversal);
  // In at 1.5 (the tick before), out at -0.75: half kept.
  EXPECT_DOUBLE_EQ(One(k, 1.6, {1.5, -0.75, -0.5, -0.25}), 0.5);
  ScenarioMeasure a = Ball(MeasureStat::kKeptAfterReversal);
  a.after = 0.2;  // two ticks after the reversal tick: 0.25
  EXPECT_DOUBLE_EQ(One(a, 1.6, {1.5, -0.75, -0.5, -0.25}), 0.25 / 1.5);
  // No reversal: nothing kept to speak of.
  EXPECT_EQ(One(k, 1.6, {1.5, 1.4}), 0.0);
}

TEST(ScenarioMeasure, ARobotsTurnRate) {
  ScenarioMeasure m = Ball(MeasureStat::kAt, MeasureSignal::kTurnRate);
  m.team = kHome;
  m.robot = 2;
  m.t = 0.2;
  const MeasuredFigure f = MeasureScenario({m}, Start(0), Series({0, 0, 0}, 7.5), kDt)[0];
  EXPECT_DOUBLE_EQ(f.value, 7.5);
  EXPECT_EQ(f.unit, "rad/s");
}

// A scenario file with `measure` appended (one [[measure]] table's keys).
std::string WithMeasure(const std::string& measure) {
  std::string s = "seconds = 2.0\nkickoff = \"home\"\n";
  return s + "[[measure]]\n" + measure;
}

std::string Error(const std::string& text) {
  try {
    ParseScenarioFile(text, "s.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(ScenarioMeasureFile, AMeasureReadsAsWritten) {
  const ScenarioFile f = ParseScenarioFile(
      WithMeasure("name = \"ramp\"\nof = \"away 3 turn_rate\"\nstat = "
                  "\"time_to_fraction\"\nfraction = 0.632\nt = 1.5\nper = 2.0\n"),
      "s.toml");
  ASSERT_EQ(f.measures.size(), 1u);
  const ScenarioMeasure& m = f.measures[0];
  EXPECT_EQ(m.name, "ramp");
  EXPECT_EQ(m.team, kAway);
  EXPECT_EQ(m.robot, 3);
  EXPECT_EQ(m.signal, MeasureSignal::kTurnRate);
  EXPECT_EQ(m.stat, MeasureStat::kTimeToFraction);
  EXPECT_EQ(m.fraction, 0.632);
  EXPECT_EQ(m.t, 1.5);
  EXPECT_EQ(m.per, 2.0);
}

TEST(ScenarioMeasureFile, ErrorsNameTheKeyAndWhatIsAllowed) {
  std::string e =
      Error(WithMeasure("name = \"a\"\nof = \"ball spin\"\nstat = \"max\"\n"));
  EXPECT_TRUE(Has(e, "s.toml:") && Has(e, "measure[0].of") &&
              Has(e, "unknown signal 'spin'") && Has(e, "speed, vx, vy, turn_rate"))
      << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball turn_rate\"\nstat = \"max\"\n"));
  EXPECT_TRUE(Has(e, "not recorded")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"home 5 speed\"\nstat = \"max\"\n"));
  EXPECT_TRUE(Has(e, "unknown robot '5'") && Has(e, "N = 0..4")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"at\"\n"));
  EXPECT_TRUE(Has(e, "missing required key 'measure[0].t'") && Has(e, "'at' needs t"))
      << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"max\"\nt = 1.0\n"));
  EXPECT_TRUE(Has(e, "measure[0].t") && Has(e, "unknown")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"at\"\nt = 3.0\n"));
  EXPECT_TRUE(Has(e, "measure[0].t") && Has(e, "3")) << e;  // past the 2 s scenario
  e =
      Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = "
                        "\"deceleration\"\nfrom = 1.0\nto = 0.5\n"));
  EXPECT_TRUE(Has(e, "later than 'from'")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"max\"\nper = 0\n"));
  EXPECT_TRUE(Has(e, "measure[0].per") && Has(e, "must not be 0")) << e;
  e = Error(WithMeasure("name = \"a b\"\nof = \"ball speed\"\nstat = \"max\"\n"));
  EXPECT_TRUE(Has(e, "measure[0].name") && Has(e, "letters, digits")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"mean\"\n"));
  EXPECT_TRUE(Has(e, "measure[0].stat") && Has(e, "time_to_fraction")) << e;
  e = Error(WithMeasure("name = \"a\"\nof = \"ball speed\"\nstat = \"max\"\n") +
            "[[measure]]\nname = \"a\"\nof = \"ball vx\"\nstat = \"max\"\n");
  EXPECT_TRUE(Has(e, "measure[1].name") && Has(e, "unique")) << e;
}

}  // namespace
}  // namespace pitchlab
