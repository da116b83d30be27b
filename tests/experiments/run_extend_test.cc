// Extending a finished run: a rerun with more pairs plays only the new games and ends
// with every file identical to a fresh run of the larger config (the manifest's
// run-specific fields aside: command, git, threads, games played/resumed, wall time,
// machine), and a smaller rerun is still refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/base/text_file.h"
#include "tests/experiments/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) { return ReadTextFile(p.string(), "test output"); }

class RunExtendTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("run_extend"); }
  std::string Config(const std::string& name, const std::string& text) {
    return testing::WriteConfig(dir_, name, text);
  }
  // `small` then `large` into one folder, `large` alone into another; every file equal.
  void ExpectExtensionMatchesFreshRun(const std::string& text, const std::string& small,
                                      const std::string& large) {
    const std::string cfg = Config("cfg", text);
    const fs::path ext = dir_ / "extended", fresh = dir_ / "fresh";
    const auto a = testing::RunPitchlab("run " + cfg + " --quiet --out " + ext.string() +
                                        " " + small);
    ASSERT_EQ(a.exit_code, 0) << a.out;
    const auto b = testing::RunPitchlab(
        "run " + cfg + " --quiet --out " + ext.string() + " " + large, true);
    ASSERT_EQ(b.exit_code, 0) << b.out;
    EXPECT_NE(b.out.find("extending the run"), std::string::npos) << b.out;
    EXPECT_NE(b.out.find("resumed from games.jsonl"), std::string::npos) << b.out;
    const auto c = testing::RunPitchlab("run " + cfg + " --quiet --threads 1 --out " +
                                        fresh.string() + " " + large);
    ASSERT_EQ(c.exit_code, 0) << c.out;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(fresh)) {
      if (e.is_regular_file()) files.push_back(e.path().filename().string());
    }
    ASSERT_GT(files.size(), 3u);
    for (const std::string& f : files) {
      ASSERT_TRUE(fs::exists(ext / f)) << f;
      if (f == "manifest.json") continue;
      // A tuning summary names its own folder ("Load it as principle(params=OUT/...)").
      std::string extended = Read(ext / f);
      for (std::size_t at; (at = extended.find(ext.string())) != std::string::npos;) {
        extended.replace(at, ext.string().size(), fresh.string());
      }
      EXPECT_EQ(extended, Read(fresh / f)) << f;
    }
    auto manifest = [](const fs::path& p) {
      nlohmann::json m = nlohmann::json::parse(Read(p / "manifest.json"));
      for (const char* k : {"command", "git", "threads", "games", "wall_seconds", "machine"})
        m.erase(k);
      // The lines an extended run cut off its stream are kept beside it (never lost).
      nlohmann::json files = nlohmann::json::array();
      for (const auto& f : m["files"]) {
        if (f.get<std::string>().rfind("games.jsonl.cut-at-line-", 0) != 0) files.push_back(f);
      }
      m["files"] = files;
      return m;
    };
    EXPECT_EQ(manifest(ext), manifest(fresh));
  }
  fs::path dir_;
};

TEST_F(RunExtendTest, TournamentWithMorePairsMatchesFreshRun) {
  ExpectExtensionMatchesFreshRun(
      "kind = \"tournament\"\nseed = 3\npairs = 1\nminutes = 0.1\n"
      "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n",
      "", "--pairs 2");
}

TEST_F(RunExtendTest, SeriesWithPrefixAndMorePairsMatchesFreshRun) {
  ExpectExtensionMatchesFreshRun(
      "kind = \"series\"\nseed = 5\npairs = 1\nminutes = 0.1\n"
      "[series]\nhome = \"chaser\"\naway = \"wall\"\nprefix_pairs = 1\n",
      "", "--pairs 3");
}

TEST_F(RunExtendTest, SweepWithMorePairsMatchesFreshRun) {
  ExpectExtensionMatchesFreshRun(
      "kind = \"sweep\"\nseed = 2\npairs = 1\nminutes = 0.1\n"
      "[sweep]\nstrategy = \"principle\"\nopponents = [\"wall\"]\n"
      "[[sweep.params]]\nname = \"k1\"\nmin = 0.0\nmax = 1.0\ncount = 2\n",
      "", "--pairs 2");
}

TEST_F(RunExtendTest, SprtWithLargerMaximumMatchesFreshRun) {
  ExpectExtensionMatchesFreshRun(
      "kind = \"sprt\"\nseed = 1\npairs = 1\nminutes = 0.1\n"
      "[sprt]\ncandidate = \"chaser\"\nbaseline = \"idle\"\nelo0 = 0\nelo1 = 400\n",
      "", "--pairs 3");
}

TEST_F(RunExtendTest, TuningWithLargerBudgetMatchesFreshRun) {
  // 1 pair x 2 games x 1 opponent per candidate, 3 candidates and the re-evaluations:
  // the small budget's search is the start of the large one's; its validation is not.
  ExpectExtensionMatchesFreshRun(
      "kind = \"tune\"\nseed = 5\npairs = 1\nminutes = 0.1\n"
      "[tune]\nparams = [\"k1\"]\nopponents = [\"wall\"]\npopulation = 3\n"
      "budget_games = 20\nvalidation_pairs = 2\n",
      "", "--set tune.budget_games=40");
  bool kept = false;
  for (const auto& e : fs::directory_iterator(dir_ / "extended")) {
    kept = kept || e.path().filename().string().rfind("games.jsonl.cut-at-line-", 0) == 0;
  }
  EXPECT_TRUE(kept) << "the smaller run's validation games are kept beside the stream";
}

TEST_F(RunExtendTest, SmallerRerunIsRefusedAndLeavesTheStream) {
  const std::string cfg =
      Config("cfg",
             "kind = \"series\"\npairs = 2\nminutes = 0.1\n"
             "[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  const fs::path out = dir_ / "o";
  ASSERT_EQ(testing::RunPitchlab("run " + cfg + " --quiet --out " + out.string()).exit_code,
            0);
  const std::string before = Read(out / "games.jsonl");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --quiet --pairs 1 --out " + out.string(), true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("'run.pairs' differs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("extended with more pairs, never cut to fewer: it has 2, this run "
                       "asks for 1"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Read(out / "games.jsonl"), before);
}

}  // namespace
}  // namespace pitchlab
