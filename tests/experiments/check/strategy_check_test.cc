// `pitchlab check` and the SDK in the experiments: the check passes the example plugin,
// warns about the SimuroSot sample's goal-area fouls, fails a plugin that crashes; a
// library's own parameters make a tuning space and are listed by `strategies --lib`.
#include "experiments/check/strategy_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/text_file.h"
#include "experiments/tune/tune_space.h"
#include "strategies/core/spec.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

std::string Example() { return "plugin(lib=" + FormatSpecScalar(PITCHLAB_EXAMPLE_PLUGIN_SO) + ")"; }

TEST(StrategyCheckTest, TheExamplePluginPasses) {
  CheckOptions o;
  o.spec = Example();
  o.games = 2;
  o.minutes = 0.5;
  const CheckReport r = CheckStrategy(o);
  EXPECT_TRUE(r.failures.empty()) << r.text;
  EXPECT_NE(r.text.find("result: passed"), std::string::npos) << r.text;
}

TEST(StrategyCheckTest, TheSimuroSotSampleIsWarnedAboutItsFouls) {
  CheckOptions o;
  o.spec = "simurosot(lib=" + FormatSpecScalar(PITCHLAB_SAMPLE_TEAM_SO) + ")";
  o.games = 2;
  const CheckReport r = CheckStrategy(o);
  EXPECT_TRUE(r.failures.empty()) << r.text;
  EXPECT_GT(r.fouls_per_game, kFoulFactor * r.reference_fouls_per_game) << r.text;
  ASSERT_FALSE(r.warnings.empty()) << r.text;
  EXPECT_NE(r.warnings[0].find("fouls per game"), std::string::npos) << r.text;
}

TEST(StrategyCheckTest, ACrashIsAFailureAndIdleRobotsAWarning) {
  CheckOptions o;
  o.spec = "plugin(lib=" +
           FormatSpecScalar(std::string(PITCHLAB_TEST_TEAMS_DIR) + "/plugin_segfault.so") + ")";
  o.games = 1;
  o.minutes = 0.2;
  const CheckReport r = CheckStrategy(o);
  ASSERT_FALSE(r.failures.empty()) << r.text;
  EXPECT_NE(r.text.find("forfeit in game 1"), std::string::npos) << r.text;
  o.spec = "idle";
  const CheckReport still = CheckStrategy(o);
  EXPECT_TRUE(still.failures.empty()) << still.text;
  EXPECT_NE(still.text.find("robot 4 never moves"), std::string::npos) << still.text;
}

TEST(StrategyCheckTest, ALibrarysParametersAreTunable) {
  TuneDef def;
  def.strategy = Example();
  def.tune_all = true;
  const TuneSpace ts = BuildTuneSpace(def, "");
  EXPECT_EQ(ts.Names(), (std::vector<std::string>{"speed", "approach", "keeper_line",
                                                  "defend_depth", "turn_gain"}));
  EXPECT_NE(ts.SpecFor(ts.start).find("plugin(lib="), std::string::npos);
}

TEST(StrategyCheckTest, StrategiesLibListsTheLibrarysTable) {
  const testing::CliResult r = testing::RunPitchlab("strategies --lib " + std::string(PITCHLAB_EXAMPLE_PLUGIN_SO));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("plugin — keeper_striker"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("defend_depth"), std::string::npos) << r.out;
  const testing::CliResult c = testing::RunPitchlab("check --strategy idle --games 1 --minutes 0.1");
  EXPECT_EQ(c.exit_code, 0) << c.out;
}

// A sweep over a parameter the library declares: one point per value, each point's
// games played by the plugin with that value.
TEST(StrategyCheckTest, ALibrarysParametersAreSweepable) {
  const std::filesystem::path dir =
      std::filesystem::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "plugin_sweep";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cfg = (dir / "sweep.toml").string();
  std::ofstream(cfg) << "kind = \"sweep\"\nseed = 3\npairs = 1\nminutes = 0.1\n"
                     << "[sweep]\nstrategy = '" << Example() << "'\n"
                     << "opponents = [\"idle\"]\n"
                     << "[[sweep.params]]\nname = \"speed\"\nmin = 0.5\nmax = 1.5\n"
                     << "count = 2\n";
  const testing::CliResult r = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir / "out").string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string games = ReadTextFile((dir / "out" / "games.jsonl").string(), "test");
  EXPECT_NE(games.find("speed=0.5"), std::string::npos) << games;
  EXPECT_NE(games.find("speed=1.5"), std::string::npos) << games;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pitchlab
