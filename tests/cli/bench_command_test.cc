// `pitchlab bench`: a fixed set of games whose hashes make the build's signature, timed
// against the Box2D-only floor in the same run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "strategies/core/registry.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

using testing::RunPitchlab;

nlohmann::json Bench(const std::string& args) {
  const testing::CliResult r = RunPitchlab("bench --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(BenchCommand, SignatureIsStableAndEveryPairingIsTimedAgainstTheFloor) {
  const nlohmann::json a = Bench("--reps 1 --minutes 0.2");
  const std::string signature = a["signature"];
  EXPECT_EQ(signature.size(), 16u);
  // Every built-in team (every registered strategy but the two foreign-library ones).
  std::set<std::string> teams;
  for (const StrategyInfo* info : RegisteredStrategies()) {
    if (info->name != "plugin" && info->name != "simurosot") teams.insert(info->name);
  }
  ASSERT_GE(teams.size(), 9u);
  const std::size_t n = teams.size(), pairings_expected = n * (n + 1) / 2;
  EXPECT_EQ(a["games"], 2 * pairings_expected);  // self-pairings included, x 2 sides
  ASSERT_EQ(a["pairings"].size(), pairings_expected);
  std::set<std::string> pairings;
  for (const auto& row : a["pairings"]) {
    pairings.insert(row["home"].get<std::string>() + "|" +
                    row["away"].get<std::string>());
    EXPECT_GT(row["seconds_per_game"].get<double>(), 0.0);
    EXPECT_GT(row["floor_seconds"].get<double>(), 0.0);
    EXPECT_GT(row["ratio"].get<double>(), 0.0);
  }
  EXPECT_EQ(pairings.size(), pairings_expected);
  for (const std::string& t : teams) EXPECT_TRUE(pairings.count(t + "|" + t)) << t;
  EXPECT_TRUE(pairings.count("chaser|chaser"));
  EXPECT_TRUE(pairings.count("principle|simurosot_default"));
  EXPECT_TRUE(pairings.count("assign|zone"));
  // Played again (two repetitions), the same games give the same signature; other
  // lengths are other games.
  EXPECT_EQ(Bench("--reps 2 --minutes 0.2")["signature"], signature);
  EXPECT_NE(Bench("--reps 1 --minutes 0.3")["signature"], signature);
  EXPECT_FALSE(a.contains("floor_is_reference"));  // only the 5-minute floor has one
}

TEST(BenchCommand, ScalingPrintsTheSpeedUpOfTwoThreads) {
  const nlohmann::json a = Bench("--reps 1 --minutes 0.05 --scaling");
  EXPECT_GT(a["speedup_2_threads"].get<double>(), 0.0);
}

TEST(BenchCommand, RefusesBadOptions) {
  EXPECT_NE(RunPitchlab("bench --reps 0").exit_code, 0);
  EXPECT_NE(RunPitchlab("bench --minutes -1").exit_code, 0);
}

}  // namespace
}  // namespace pitchlab
