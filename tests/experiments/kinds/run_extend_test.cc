// Extending a finished run: a rerun with more pairs plays only the new games and ends
// with every file identical to a fresh run of the larger config (the manifest's
// run-specific fields aside: command, git, threads, games played/resumed, wall time,
// machine), and a smaller rerun is still refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "tests/cli_runner.h"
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
    ExpectExtensionMatchesFreshRun(cfg + " " + small, cfg + " " + large);
  }
  // `pitchlab run SMALL` then `run LARGE` into one folder (each a config and its
  // options), LARGE alone into another; every file equal. Returns the extension's output.
  std::string ExpectExtensionMatchesFreshRun(const std::string& small,
                                             const std::string& large) {
    const fs::path ext = dir_ / "extended", fresh = dir_ / "fresh";
    const auto a =
        testing::RunPitchlab("run " + small + " --quiet --out " + ext.string());
    EXPECT_EQ(a.exit_code, 0) << a.out;
    const auto b =
        testing::RunPitchlab("run " + large + " --quiet --out " + ext.string(), true);
    EXPECT_EQ(b.exit_code, 0) << b.out;
    EXPECT_NE(b.out.find("extending the run"), std::string::npos) << b.out;
    EXPECT_NE(b.out.find("resumed from games.jsonl"), std::string::npos) << b.out;
    const auto c = testing::RunPitchlab("run " + large + " --quiet --threads 1 --out " +
                                        fresh.string());
    EXPECT_EQ(c.exit_code, 0) << c.out;
    ExpectSameFiles(ext, fresh);
    return b.out;
  }
  void ExpectSameFiles(const fs::path& ext, const fs::path& fresh) {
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
    EXPECT_FALSE(fs::exists(ext / "games.jsonl.extending")) << "the side file is gone";
    // Kept replays: the same games under the same names.
    if (fs::exists(fresh / "replays")) {
      std::vector<std::string> ours, theirs;
      for (const auto& e : fs::directory_iterator(ext / "replays"))
        ours.push_back(e.path().filename().string());
      for (const auto& e : fs::directory_iterator(fresh / "replays"))
        theirs.push_back(e.path().filename().string());
      std::sort(ours.begin(), ours.end());
      std::sort(theirs.begin(), theirs.end());
      EXPECT_EQ(ours, theirs);
      for (const std::string& f : theirs) {
        if (fs::exists(ext / "replays" / f)) {
          EXPECT_EQ(Read(ext / "replays" / f), Read(fresh / "replays" / f)) << f;
        }
      }
    }
    auto manifest = [](const fs::path& p) {
      nlohmann::json m = nlohmann::json::parse(Read(p / "manifest.json"));
      for (const char* k :
           {"command", "git", "threads", "games", "wall_seconds", "machine"})
        m.erase(k);
      // The lines an extended run cut off its stream are kept beside it (never lost).
      nlohmann::json files = nlohmann::json::array();
      for (const auto& f : m["files"]) {
        if (f.get<std::string>().rfind("games.jsonl.cut-at-line-", 0) != 0)
          files.push_back(f);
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

// Four entrants instead of three (and one more pair): the stored games are written again
// in the larger run's order, only the new encounters are played.
const char* const kThreeEntrants =
    "kind = \"tournament\"\nseed = 3\npairs = 1\nminutes = 0.1\nkeep_replays = "
    "\"first:5,goals\"\n"
    "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n";
const char* const kFourEntrants =
    "kind = \"tournament\"\nseed = 3\npairs = 2\nminutes = 0.1\nkeep_replays = "
    "\"first:5,goals\"\n"
    "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\", \"random\"]\n";

TEST_F(RunExtendTest, TournamentWithAnEntrantAddedMatchesFreshRun) {
  const std::string small = Config("three", kThreeEntrants);
  const std::string large = Config("four", kFourEntrants);
  const std::string out = ExpectExtensionMatchesFreshRun(small, large);
  EXPECT_NE(out.find("pairs 1 -> 2, entrants 3 -> 4"), std::string::npos) << out;
  // 3 encounters x 1 pair x 2 games kept; 6 x 2 x 2 = 24 in all.
  EXPECT_NE(out.find("18 games played, 6 resumed"), std::string::npos) << out;
}

TEST_F(RunExtendTest, AnEntrantExtensionKilledMidwayResumesToTheFreshRun) {
  const std::string small = Config("three", kThreeEntrants);
  const std::string large = Config("four", kFourEntrants);
  const fs::path fresh = dir_ / "fresh", cut = dir_ / "cut", early = dir_ / "early";
  ASSERT_EQ(
      testing::RunPitchlab("run " + large + " --quiet --out " + fresh.string()).exit_code,
      0);
  ASSERT_EQ(
      testing::RunPitchlab("run " + small + " --quiet --out " + cut.string()).exit_code,
      0);
  fs::copy(cut, early, fs::copy_options::recursive);
  const std::string small_stream = Read(cut / "games.jsonl");
  // Killed after 9 games of the extension: the stream holds the larger run's header and
  // its first 9 games, the side file the smaller run's games, plus a torn line.
  const std::string games = Read(fresh / "games.jsonl");
  std::size_t pos = 0;
  for (int line = 0; line < 10; ++line) pos = games.find('\n', pos) + 1;
  WriteFileAtomically((cut / "games.jsonl.extending").string(), small_stream);
  WriteFileAtomically((cut / "games.jsonl").string(),
                      games.substr(0, pos) + games.substr(pos, 30));
  fs::remove_all(cut / "replays");  // the extension removed them before starting over
  const auto r =
      testing::RunPitchlab("run " + large + " --quiet --out " + cut.string(), true);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // The 9 games in the stream include all 6 stored ones (pair 0 of the 3 old encounters
  // comes first): none is written twice, 15 are played.
  EXPECT_NE(r.out.find("15 games played, 9 resumed"), std::string::npos) << r.out;
  ExpectSameFiles(cut, fresh);
  // Killed between moving the games aside and starting the stream over: both files hold
  // the smaller run.
  WriteFileAtomically((early / "games.jsonl.extending").string(), small_stream);
  const auto e =
      testing::RunPitchlab("run " + large + " --quiet --out " + early.string(), true);
  EXPECT_EQ(e.exit_code, 0) << e.out;
  EXPECT_NE(e.out.find("18 games played, 6 resumed"), std::string::npos) << e.out;
  ExpectSameFiles(early, fresh);
}

TEST_F(RunExtendTest, AnEntrantInsertedBeforeTheStoredOnesIsRefused) {
  const std::string small = Config("three", kThreeEntrants);
  const std::string other =
      Config("other",
             "kind = \"tournament\"\nseed = 3\npairs = 1\nminutes = 0.1\n"
             "keep_replays = \"first:5,goals\"\n"
             "[tournament]\nentrants = [\"random\", \"chaser\", \"wall\", \"idle\"]\n");
  const fs::path out = dir_ / "o";
  ASSERT_EQ(
      testing::RunPitchlab("run " + small + " --quiet --out " + out.string()).exit_code,
      0);
  const std::string before = Read(out / "games.jsonl");
  const auto r =
      testing::RunPitchlab("run " + other + " --quiet --out " + out.string(), true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("'run.entrants[0]': it was strategy 'chaser', now 'random'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("added at the end of its list"), std::string::npos) << r.out;
  EXPECT_EQ(Read(out / "games.jsonl"), before);
  EXPECT_FALSE(fs::exists(out / "games.jsonl.extending"));
}

TEST_F(RunExtendTest, SweepWithAnOpponentAddedMatchesFreshRun) {
  const std::string head =
      "kind = \"sweep\"\nseed = 2\npairs = 1\nminutes = 0.1\n"
      "[sweep]\nstrategy = \"principle\"\n";
  const std::string params =
      "[[sweep.params]]\nname = \"k1\"\nmin = 0.0\nmax = 1.0\ncount = 2\n";
  const std::string small = Config("one", head + "opponents = [\"wall\"]\n" + params);
  const std::string large =
      Config("two", head + "opponents = [\"wall\", \"idle\"]\n" + params);
  const std::string out = ExpectExtensionMatchesFreshRun(small, large);
  EXPECT_NE(out.find("4 games played, 4 resumed"), std::string::npos) << out;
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
  const std::string cfg = Config("cfg",
                                 "kind = \"series\"\npairs = 2\nminutes = 0.1\n"
                                 "[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  const fs::path out = dir_ / "o";
  ASSERT_EQ(
      testing::RunPitchlab("run " + cfg + " --quiet --out " + out.string()).exit_code, 0);
  const std::string before = Read(out / "games.jsonl");
  const auto r = testing::RunPitchlab(
      "run " + cfg + " --quiet --pairs 1 --out " + out.string(), true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("'run.pairs': 2 in the folder, 1 in this run (a run is extended "
                       "with more pairs, never cut to fewer)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Read(out / "games.jsonl"), before);
}

}  // namespace
}  // namespace pitchlab
