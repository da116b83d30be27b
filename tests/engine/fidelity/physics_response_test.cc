// The physics presets against the response table they were calibrated to
// (tests/engine/fidelity/reference.csv; how each response is played and measured:
// engine/physics_response.h). Each row must hold within its tolerance; the control
// shows the comparison can fail: the default physics misses most FIRASim rows.
#include "engine/physics_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/match_config_fields.h"

namespace pitchlab {
namespace {

struct ReferenceRow {
  std::string preset, response, unit;
  double value = 0.0, tolerance = 0.0;
};

std::vector<ReferenceRow> ReadReference() {
  const std::string path =
      std::string(PITCHLAB_SOURCE_DIR) + "/tests/engine/fidelity/reference.csv";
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

std::map<std::string, double> Measured(const std::string& preset) {
  MatchConfig c;
  SetMatchField(c, "physics", preset);
  std::map<std::string, double> m;
  for (const PhysicsResponse& r : MeasurePhysicsResponses(c)) m[r.name] = r.value;
  return m;
}

// The rows of `reference_preset` that `measured` misses, as text.
std::vector<std::string> Misses(const std::vector<ReferenceRow>& rows,
                                const std::string& reference_preset,
                                const std::map<std::string, double>& measured) {
  std::vector<std::string> out;
  for (const ReferenceRow& r : rows) {
    if (r.preset != reference_preset) continue;
    const auto it = measured.find(r.response);
    if (it == measured.end()) {
      out.push_back(r.response + ": not measured");
      continue;
    }
    const double rel = std::abs(it->second - r.value) / std::abs(r.value);
    if (!(rel <= r.tolerance)) {
      std::ostringstream s;
      s << r.response << ": " << it->second << " " << r.unit << ", reference " << r.value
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
    const std::map<std::string, double> measured = Measured(preset);
    // The figures docs/physics.md quotes, in the test's log (ctest -V).
    for (const auto& [name, value] : measured)
      std::printf("%s %s %.4g\n", preset.c_str(), name.c_str(), value);
    const std::vector<std::string> misses = Misses(rows, preset, measured);
    for (const std::string& m : misses) ADD_FAILURE() << preset << ": " << m;
  }
}

TEST(PhysicsResponse, TheDefaultPhysicsMissesMostFiraSimRows) {
  // The control: the comparison is sharp enough to tell the two simulators apart.
  const std::vector<std::string> misses =
      Misses(ReadReference(), "firasim", Measured(kDefaultPhysics));
  EXPECT_GE(misses.size(), 6u);
}

TEST(PhysicsResponse, ExplicitKeysOverrideThePresetInTheResponses) {
  MatchConfig c;
  ApplyMatchSettings(c, {ParseMatchAssignment("physics=firasim"),
                         ParseMatchAssignment("robot.wheel_force=5.624")});
  std::map<std::string, double> m;
  for (const PhysicsResponse& r : MeasurePhysicsResponses(c)) m[r.name] = r.value;
  // Twice the force: the ramp takes half the time (1.42 s -> ~0.71 s).
  EXPECT_NEAR(m["time_to_63pct_speed"], 0.5 * Measured("firasim")["time_to_63pct_speed"],
              0.05);
}

}  // namespace
}  // namespace pitchlab
