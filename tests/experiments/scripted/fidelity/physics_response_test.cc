// The physics presets against the response table they were calibrated to
// (tests/experiments/scripted/fidelity/reference.csv), measured as a user would:
// every scenario of experiments/scenarios/physics/ played under `--match physics=P`,
// its [[measure]] figures read by name. Each row must hold within its tolerance; the
// controls show the comparison can fail: the default physics misses most FIRASim rows,
// and one key off the preset moves the figure it governs out of its tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/physics_preset.h"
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

}  // namespace
}  // namespace pitchlab
