// `pitchlab check` and the SDK in the experiments: the check passes the example plugin,
// warns about the SimuroSot sample's goal-area fouls, fails a plugin that crashes, and
// plays the games `pitchlab match` plays with the same seed; a library's own parameters
// make a tuning space and are listed by `strategies --lib`.
#include "experiments/check/strategy_check.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "base/text_file.h"
#include "experiments/tune/tune_space.h"
#include "strategies/core/spec.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

std::string Example() {
  return "plugin(lib=" + FormatSpecScalar(PITCHLAB_EXAMPLE_PLUGIN_SO) + ")";
}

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
  o.spec =
      "plugin(lib=" +
      FormatSpecScalar(std::string(PITCHLAB_TEST_TEAMS_DIR) + "/plugin_segfault.so") +
      ")";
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

// The seed contract: game k of `check --strategy X --opponent O --games G --seed S` is
// game k of `match --home X --away O --games G --seed S`, so a flagged game can be
// played again there; the reference's games are those of `match --home REFERENCE`.
TEST(StrategyCheckTest, GameKHasTheMatchHashOfGameKOfPitchlabMatch) {
  CheckOptions o;
  o.spec = "chaser(wall_margin=0.1)";
  o.opponent = "wall";
  o.reference = "simurosot_default";
  o.games = 3;  // odd: the last pair's first game only, as `match` plays it
  o.minutes = 0.1;
  o.seed = 11;
  const CheckReport r = CheckStrategy(o);
  ASSERT_EQ(r.hashes.size(), 3u) << r.text;
  ASSERT_EQ(r.reference_hashes.size(), 3u) << r.text;
  auto match_hashes = [&](const std::string& home) {
    const testing::CliResult m =
        testing::RunPitchlab("match --home '" + home + "' --away '" + o.opponent +
                             "' --games 3 --minutes 0.1 --seed 11 --json --quiet");
    EXPECT_EQ(m.exit_code, 0) << m.out;
    const nlohmann::json j = nlohmann::json::parse(m.out);
    std::vector<std::string> out;
    for (const auto& g : j.at("games")) {
      out.push_back(g.at("hash").get<std::string>());
    }
    return out;
  };
  const std::vector<std::string> ours = match_hashes(o.spec);
  const std::vector<std::string> reference = match_hashes(o.reference);
  ASSERT_EQ(ours.size(), 3u);
  ASSERT_EQ(reference.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(fmt::format("{:016x}", r.hashes[k]), ours[k]) << "game " << k + 1;
    EXPECT_EQ(fmt::format("{:016x}", r.reference_hashes[k]), reference[k])
        << "game " << k + 1;
  }
  // The report names that command and game 1's hash.
  EXPECT_NE(r.text.find("`pitchlab match --home 'chaser(wall_margin=0.1)' --away 'wall' "
                        "--games 3 --minutes 0.1 --seed 11`"),
            std::string::npos)
      << r.text;
  EXPECT_NE(r.text.find("ok (hash " + ours[0] + ")"), std::string::npos) << r.text;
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
  const testing::CliResult r =
      testing::RunPitchlab("strategies --lib " + std::string(PITCHLAB_EXAMPLE_PLUGIN_SO));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("plugin — keeper_striker"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("defend_depth"), std::string::npos) << r.out;
  const testing::CliResult c =
      testing::RunPitchlab("check --strategy idle --games 1 --minutes 0.1");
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
