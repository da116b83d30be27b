// `pitchlab tune` end to end: every file, best.toml loadable as a spec, clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "base/text_file.h"
#include "strategies/core/registry.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::RunPitchlab;

std::string ReadFile(const std::string& path) {
  return ReadTextFile(path, "test output");
}

TEST(TuneCommandTest, WritesEveryFileAndBestLoadsAsASpec) {
  const std::string out = testing::FreshTestDir("tune_command").string() + "/out";
  fs::remove_all(out);
  const std::string args =
      "tune --strategy principle --tune k1,swap_margin=0.05:0.4 --fix shot_margin=0.06 "
      "--against 'simurosot_default:2;chaser' --algorithm cmaes --population 3 "
      "--budget-games 80 --pairs-per-candidate 2 --minutes 0.2 --seed 5 --threads 2 "
      "--start k1=0.3 --validation-pairs 2 --quiet --out " +
      out;
  const auto r = RunPitchlab(args);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("k1 = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("head to head vs principle"), std::string::npos) << r.out;
  for (const char* f : {"games.jsonl", "trace.jsonl", "trace.csv", "best.toml",
                        "validation.json", "summary.json", "convergence.svg"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  // best.toml holds the fixed and tuned values and loads as a spec.
  const std::string toml = ReadFile(out + "/best.toml");
  EXPECT_NE(toml.find("shot_margin = 0.06"), std::string::npos) << toml;
  EXPECT_NE(toml.find("swap_margin = "), std::string::npos) << toml;
  const StrategyDef loaded = ResolveStrategy("principle(params=" + out + "/best.toml)");
  EXPECT_EQ(loaded.values.GetDouble("shot_margin"), 0.06);
  const double swap = loaded.values.GetDouble("swap_margin");
  EXPECT_GE(swap, 0.05);
  EXPECT_LE(swap, 0.4);
  // summary.json agrees with best.toml; validation.json has both opponents and the SPRT.
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"))["tune"];
  EXPECT_EQ(summary["best"]["params"]["swap_margin"].get<double>(), swap);
  EXPECT_EQ(summary["best"]["params"]["k1"].get<double>(), loaded.values.GetDouble("k1"));
  const auto validation = nlohmann::json::parse(ReadFile(out + "/validation.json"));
  EXPECT_EQ(validation["against"].size(), 2u);
  EXPECT_EQ(validation["against"][1]["opponent"], "chaser");
  EXPECT_TRUE(validation["head_to_head"]["sprt"].contains("status"));
  const std::string csv = ReadFile(out + "/trace.csv");
  EXPECT_EQ(
      csv.rfind("eval,kind,generation,candidate,subject,against,k1,swap_margin,", 0), 0u);
  EXPECT_EQ(ReadFile(out + "/convergence.svg").rfind("<svg", 0), 0u);

  // The same command again resumes everything and changes no byte.
  const std::string summary_text = ReadFile(out + "/summary.json");
  const auto again = RunPitchlab(args);
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("resumed"), std::string::npos) << again.out;
  EXPECT_EQ(ReadFile(out + "/summary.json"), summary_text);
  fs::remove_all(out);
}

// --hall-of-fame: the champions are in the console report, summary.md and the header.
TEST(TuneCommandTest, HallOfFameFlagsReachTheRunAndItsReport) {
  const std::string out = testing::FreshTestDir("tune_command").string() + "/out";
  fs::remove_all(out);
  const auto r = RunPitchlab(
      "tune --strategy chaser --tune keeper_line,keeper_reach --against 'idle;random' "
      "--hall-of-fame 1 --hall-of-fame-weight 2 --population 3 --step 0.5 "
      "--budget-games 200 --pairs-per-candidate 1 --minutes 0.2 --seed 11 --threads 2 "
      "--validation-pairs 2 --quiet --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("hall of fame: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(champion "), std::string::npos) << r.out;
  const std::string md = ReadFile(out + "/summary.md");
  EXPECT_NE(md.find("## Hall of fame (1 kept at most, weight 2 each)"), std::string::npos)
      << md;
  EXPECT_NE(md.find("champion (index)"), std::string::npos) << md;
  std::ifstream in(out + "/games.jsonl");
  std::string header;
  std::getline(in, header);
  const auto run = nlohmann::json::parse(header)["run"];
  EXPECT_EQ(run["hall_of_fame"]["size"], 1);
  EXPECT_EQ(run["hall_of_fame"]["weight"], 2.0);
  const auto bad = RunPitchlab(
      "tune --strategy chaser --tune keeper_line --against idle --budget-games 50 "
      "--hall-of-fame -1",
      true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("--hall-of-fame"), std::string::npos) << bad.out;
  fs::remove_all(out);
}

// --hall-of-fame-weight takes what the config key takes: (0, 1e6].
TEST(TuneCommandTest, HallOfFameWeightRangeIsTheConfigKeys) {
  const std::string head =
      "tune --strategy chaser --tune keeper_line --against idle --hall-of-fame 1 "
      "--hall-of-fame-weight ";
  for (const char* w : {"0", "-1", "2e6"}) {
    const auto bad = RunPitchlab(head + w + " --budget-games 50", true);
    EXPECT_NE(bad.exit_code, 0) << w;
    EXPECT_NE(bad.out.find("--hall-of-fame-weight"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("must be in (0, 1e+06]"), std::string::npos) << bad.out;
  }
  // 1e-7 (below the old 1e-6 floor) passes the flag's check: the run fails later, on
  // its budget, not on the weight.
  const std::string out = (testing::FreshTestDir("tune_command") / "out").string();
  const auto small = RunPitchlab(head + "1e-7 --budget-games 2 --out " + out, true);
  fs::remove_all(out);
  EXPECT_NE(small.exit_code, 0);
  EXPECT_EQ(small.out.find("--hall-of-fame-weight"), std::string::npos) << small.out;
  EXPECT_NE(small.out.find("budget_games"), std::string::npos) << small.out;
}

TEST(TuneCommandTest, BadInputNamesTheOption) {
  auto r = RunPitchlab(
      "tune --tune k1,posession_distance --against simurosot_default --budget-games 50 "
      "--out /tmp/pitchlab_tune_never",
      true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("did you mean 'possession_distance'"), std::string::npos) << r.out;
  r = RunPitchlab("tune --tune k1 --against 'simurosot_default:zero' --budget-games 50",
                  true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("--against"), std::string::npos) << r.out;
  r = RunPitchlab(
      "tune --tune k1 --against simurosot_default --budget-games 50 --objective wins",
      true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("--objective"), std::string::npos) << r.out;
  r = RunPitchlab("tune --help", true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--budget-games"), std::string::npos);
  EXPECT_NE(r.out.find("--validation-pairs"), std::string::npos);
  EXPECT_FALSE(fs::exists("/tmp/pitchlab_tune_never/games.jsonl"));
}

// A refused algorithm option or budget leaves no stream, so the corrected command then
// runs in the same folder (it was refused as "a different run").
TEST(TuneCommandTest, ARefusedRunLeavesNothingThatBlocksTheCorrectedOne) {
  const std::string out = testing::FreshTestDir("tune_command").string() + "/out";
  fs::remove_all(out);
  const std::string head =
      "tune --strategy chaser --tune keeper_line --against idle --population 2 "
      "--pairs-per-candidate 1 --minutes 0.1 --seed 3 --threads 2 --validation-pairs 0 "
      "--quiet --out " +
      out + " ";
  for (const char* bad : {"--budget-games 40 --algorithm-option restarts=sometimes",
                          "--budget-games 40 --algorithm-option nope=1",
                          "--budget-games 7"}) {  // the minimum: 2 x 2 + 2 x 2 = 8
    const auto r = RunPitchlab(head + bad, true);
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_FALSE(fs::exists(out + "/games.jsonl")) << bad << ": " << r.out;
  }
  const auto small = RunPitchlab(head + "--budget-games 7", true);
  EXPECT_NE(small.out.find("smallest meaningful budget, 8:"), std::string::npos)
      << small.out;
  const auto ok = RunPitchlab(head + "--budget-games 8");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_TRUE(fs::exists(out + "/games.jsonl"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace pitchlab
