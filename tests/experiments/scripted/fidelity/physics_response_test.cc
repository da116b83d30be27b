// The physics presets against the response table they were calibrated to
// (tests/experiments/scripted/fidelity/reference.csv), measured as a user would:
// every scenario of experiments/scenarios/physics/ played under `--match physics=P`,
// its [[measure]] figures read by name. Each row must hold within its tolerance; the
// controls show the comparison can fail: the default physics misses most FIRASim rows,
// and one key off the preset moves the figure it governs out of its tolerance. And the
// firasim preset against FIRASim's own curves, frame by frame (firasim_curves.csv,
// measured by tools/firasim_curves): every curve within 10% of its peak.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/physics_preset.h"
#include "experiments/scripted/scenario_measure.h"
#include "experiments/scripted/scenario_run.h"

namespace pitchlab {
namespace {

const std::string kFolder =
    std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/physics";

struct ReferenceRow {
  std::string preset, response, unit;
  double value = 0.0, tolerance = 0.0;
};

std::vector<ReferenceRow> ReadReference() {
  const std::string path = std::string(PITCHLAB_SOURCE_DIR) +
                           "/tests/experiments/scripted/fidelity/reference.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<ReferenceRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() == 4) cells.emplace_back();  // a trailing empty cell
    EXPECT_EQ(cells.size(), 5u) << path << ": " << line;
    if (cells.size() != 5) continue;
    rows.push_back(
        {cells[0], cells[1], cells[3], std::stod(cells[2]), std::stod(cells[4])});
  }
  return rows;
}

std::vector<std::string> ScenarioPaths() {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(kFolder))
    if (e.path().extension() == ".toml") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());  // directory order is not deterministic
  return paths;
}

// Every figure of every physics scenario under `flags` (e.g. {"physics=firasim"}), by
// name; a name measured twice is a failure.
std::map<std::string, MeasuredFigure> Measured(const std::vector<std::string>& flags) {
  std::map<std::string, MeasuredFigure> m;
  for (const std::string& path : ScenarioPaths()) {
    for (const MeasuredFigure& f : RunScenario(ReadScenarioFile(path, flags)).measures) {
      EXPECT_TRUE(m.emplace(f.name, f).second) << f.name << " measured twice";
    }
  }
  return m;
}

// The rows of `reference_preset` that `measured` misses, as text.
std::vector<std::string> Misses(const std::vector<ReferenceRow>& rows,
                                const std::string& reference_preset,
                                const std::map<std::string, MeasuredFigure>& measured) {
  std::vector<std::string> out;
  for (const ReferenceRow& r : rows) {
    if (r.preset != reference_preset) continue;
    const auto it = measured.find(r.response);
    if (it == measured.end()) {
      out.push_back(r.response + ": not measured");
      continue;
    }
    const double value = it->second.value;
    const double rel = std::abs(value - r.value) / std::abs(r.value);
    if (it->second.unit != r.unit) {
      out.push_back(r.response + ": unit '" + it->second.unit + "', reference '" +
                    r.unit + "'");
    } else if (!(rel <= r.tolerance)) {
      std::ostringstream s;
      s << r.response << ": " << value << " " << r.unit << ", reference " << r.value
        << " (off by " << 100.0 * rel << "%, tolerance " << 100.0 * r.tolerance << "%)";
      out.push_back(s.str());
    }
  }
  return out;
}

TEST(PhysicsResponse, EveryPresetHoldsEveryRowOfItsReference) {
  const std::vector<ReferenceRow> rows = ReadReference();
  for (const std::string& preset : PhysicsPresetNames()) {
    std::size_t n = 0;
    for (const ReferenceRow& r : rows) n += r.preset == preset ? 1 : 0;
    EXPECT_EQ(n, 9u) << preset << " has no full reference";
    const std::map<std::string, MeasuredFigure> measured =
        Measured({"physics=" + preset});
    // The figures docs/physics.md quotes, in the test's log (ctest -V).
    for (const auto& [name, f] : measured)
      std::printf("%s %s %.4g %s\n", preset.c_str(), name.c_str(), f.value,
                  f.unit.c_str());
    for (const std::string& m : Misses(rows, preset, measured))
      ADD_FAILURE() << preset << ": " << m;
  }
}

TEST(PhysicsResponse, TheDefaultPhysicsMissesMostFiraSimRows) {
  // The control: the comparison is sharp enough to tell the two simulators apart.
  const std::vector<std::string> misses =
      Misses(ReadReference(), "firasim", Measured({}));
  EXPECT_GE(misses.size(), 6u);
}

TEST(PhysicsResponse, OneKeyOffThePresetMovesItsRowOutOfTolerance) {
  // Explicit keys override the preset: twice the wheel force halves the ramp (1.42 s ->
  // ~0.71 s), which the step row catches and the other robot-free rows do not see.
  const std::vector<ReferenceRow> rows = ReadReference();
  const std::map<std::string, MeasuredFigure> m =
      Measured({"physics=firasim", "robot.wheel_force=5.624"});
  EXPECT_NEAR(m.at("time_to_63pct_speed").value, 0.71, 0.05);
  const std::vector<std::string> misses = Misses(rows, "firasim", m);
  EXPECT_TRUE(std::any_of(misses.begin(), misses.end(), [](const std::string& s) {
    return s.rfind("time_to_63pct_speed:", 0) == 0;
  })) << misses.size();
  for (const std::string& s : misses) {
    EXPECT_TRUE(s.rfind("ball_", 0) != 0 && s.rfind("wall_", 0) != 0) << s;
  }
}

// FIRASim's curves (firasim_curves.csv beside this file): stage -> (t, value) per frame.
std::map<std::string, std::vector<std::pair<double, double>>> ReadCurves() {
  const std::string path = std::string(PITCHLAB_SOURCE_DIR) +
                           "/tests/experiments/scripted/fidelity/firasim_curves.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::map<std::string, std::vector<std::pair<double, double>>> curves;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("stage,", 0) == 0) continue;
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    EXPECT_NE(b, std::string::npos) << path << ": " << line;
    if (b == std::string::npos) continue;
    curves[line.substr(0, a)].emplace_back(std::stod(line.substr(a + 1, b - a - 1)),
                                           std::stod(line.substr(b + 1)));
  }
  return curves;
}

// A stage of the curves: its scenario and the signal it records.
struct CurveStage {
  std::string stage;     // its name in firasim_curves.csv and its scenario file's
  int team;              // -1: the ball; else home robot 1
  MeasureSignal signal;  // what the curve records
};

// Every curve within 10% of its peak at every frame, as the table's rows within 10%.
// Where the curves differ most (measured: PhysicsResponse.TheFiraSimPresetFollows-
// FiraSimsCurves prints it): the turn ramp (FIRASim's eases off near the top, the
// preset's constant one does not: 4.5%) and the wall bounce (FIRASim's ball hops and
// lands 80 ms later, a step down; pitchlab's slides back to rolling: 8%).
constexpr double kCurveTolerance = 0.10;

const std::vector<CurveStage>& CurveStages() {
  static const std::vector<CurveStage> stages = {
      {"step", kHome, MeasureSignal::kSpeed},
      {"turn", kHome, MeasureSignal::kTurnRate},
      {"roll", -1, MeasureSignal::kSpeed},
      {"head_on_2.9", -1, MeasureSignal::kSpeed},
      {"head_on_1.0", -1, MeasureSignal::kSpeed},
      {"wall_bounce", -1, MeasureSignal::kVy},
  };
  return stages;
}

// FIRASim's frame (s): the slack in time each point of a curve is allowed, since the two
// simulators step different frames (16 ms and 1/60 s) and an event (a hit, a bounce)
// lands in a frame of each.
constexpr double kFrameSlack = 0.016;

// The largest difference between pitchlab's curve of `s` under `flags` and FIRASim's,
// as a fraction of FIRASim's largest |value|: at each of FIRASim's frames, the nearest
// pitchlab's curve comes to it within kFrameSlack either side (linear between ticks).
double CurveMiss(const CurveStage& s, const std::vector<std::pair<double, double>>& ref,
                 const std::vector<std::string>& flags) {
  const ScenarioFile f = ReadScenarioFile(kFolder + "/" + s.stage + ".toml", flags);
  ScenarioMeasure m;
  m.team = s.team;
  m.robot = 1;
  m.signal = s.signal;
  const std::vector<double> series =
      MeasureSeries(m, ScenarioStartRecord(f), RunScenario(f).replay);
  const double dt = f.match.Dt();
  const auto ours = [&](double t) {
    const double k = std::clamp(t / dt, 0.0, static_cast<double>(series.size() - 1));
    const std::size_t i = std::min(series.size() - 2, static_cast<std::size_t>(k));
    return series[i] + (series[i + 1] - series[i]) * (k - static_cast<double>(i));
  };
  double peak = 0.0, miss = 0.0;
  for (const auto& [t, v] : ref) peak = std::max(peak, std::abs(v));
  for (const auto& [t, v] : ref) {
    if (t > f.seconds + 1e-9) break;
    double nearest = std::abs(ours(t) - v);
    for (int j = -8; j <= 8; ++j)
      nearest = std::min(nearest, std::abs(ours(t + kFrameSlack * j / 8.0) - v));
    miss = std::max(miss, nearest);
  }
  return miss / peak;
}

TEST(PhysicsResponse, TheFiraSimPresetFollowsFiraSimsCurves) {
  const auto curves = ReadCurves();
  for (const CurveStage& s : CurveStages()) {
    ASSERT_TRUE(curves.count(s.stage)) << s.stage << " missing from firasim_curves.csv";
    const double miss = CurveMiss(s, curves.at(s.stage), {"physics=firasim"});
    std::printf("curve %s: largest difference %.3f of its peak (tolerance %.2f)\n",
                s.stage.c_str(), miss, kCurveTolerance);
    EXPECT_LE(miss, kCurveTolerance) << s.stage;
  }
}

TEST(PhysicsResponse, TheDefaultPhysicsMissesEveryFiraSimCurve) {
  // The control: the default physics misses every curve (first-order motors against
  // FIRASim's ramps, a ball slowing at 0.9 m/s^2, a harder kick, a spinless bounce).
  const auto curves = ReadCurves();
  for (const CurveStage& s : CurveStages()) {
    const double miss = CurveMiss(s, curves.at(s.stage), {});
    std::printf("default physics, curve %s: largest difference %.3f of its peak\n",
                s.stage.c_str(), miss);
    EXPECT_GT(miss, kCurveTolerance) << s.stage;
  }
}

}  // namespace
}  // namespace pitchlab
