// `pitchlab check` and the SDK in the experiments: the check passes the example plugin,
// warns about the SimuroSot sample's goal-area fouls, fails a plugin that crashes; a
// library's own parameters make a tuning space and are listed by `strategies --lib`.
#include "experiments/commands/strategy_check.h"

#include <gtest/gtest.h>

#include <string>

#include "experiments/tune/tune_space.h"
#include "strategies/spec.h"
#include "tests/experiments/cli_runner.h"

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
  const TuneSpace ts = BuildTuneSpace(def);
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

}  // namespace
}  // namespace pitchlab
