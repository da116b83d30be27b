// `pitchlab run` end to end: every file is written, the data and summaries are
// byte-identical on a rerun and at 1 vs 2 threads, and an interrupted run resumes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/text_file.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) { return ReadTextFile(p.string(), "test output"); }

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("run_command"); }
  std::string Config(const std::string& name, const std::string& text) {
    return testing::WriteConfig(dir_, name, text);
  }
  fs::path dir_;
};

const char* kSweep =
    "kind = \"sweep\"\nseed = 9\npairs = 2\nminutes = 0.2\n"
    "[sweep]\nstrategy = \"principle\"\nopponents = [\"simurosot_default\"]\n"
    "[[sweep.params]]\nname = \"k1\"\nmin = 0.0\nmax = 1.0\ncount = 3\n";

TEST_F(RunCommandTest, SweepWritesEveryFileAndIsByteIdenticalAcrossThreads) {
  const std::string cfg = Config("tiny_sweep", kSweep);
  const auto a = testing::RunPitchlab("run " + cfg + " --quiet --threads 1 --out " +
                                      (dir_ / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_NE(a.out.find("report: "), std::string::npos);
  const auto b = testing::RunPitchlab("run " + cfg + " --quiet --threads 2 --out " +
                                      (dir_ / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  for (const char* f :
       {"manifest.json", "games.jsonl", "summary.json", "summary.md", "points.csv",
        "points.jsonl", "goal_diff.svg", "possession.svg", "passes.svg", "fouls.svg"}) {
    EXPECT_TRUE(fs::exists(dir_ / "a" / f)) << f;
  }
  for (const char* f : {"games.jsonl", "summary.json", "summary.md", "points.csv",
                        "points.jsonl", "goal_diff.svg"}) {
    EXPECT_EQ(Read(dir_ / "a" / f), Read(dir_ / "b" / f)) << f;
  }
  // 3 points x 1 opponent x 2 pairs x 2 games, plus the header line.
  const std::string games = Read(dir_ / "a" / "games.jsonl");
  EXPECT_EQ(std::count(games.begin(), games.end(), '\n'), 13);
  const std::string csv = Read(dir_ / "a" / "points.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("principle(k1=0.5)"), std::string::npos);
  const auto manifest = nlohmann::json::parse(Read(dir_ / "a" / "manifest.json"));
  EXPECT_EQ(manifest["config_hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(manifest["threads"]["requested"], 1);
  EXPECT_TRUE(manifest["dependencies"].contains("box2d"));
  EXPECT_TRUE(manifest["git"].contains("commit"));
  EXPECT_EQ(manifest["config"]["sweep"]["params"][0]["name"], "k1");
  const auto summary = nlohmann::json::parse(Read(dir_ / "a" / "summary.json"));
  EXPECT_EQ(summary["config_hash"], manifest["config_hash"]);
  ASSERT_EQ(summary["sweep"]["points"].size(), 3u);
  EXPECT_EQ(summary["sweep"]["points"][2]["values"]["k1"], 1.0);
  EXPECT_EQ(summary["sweep"]["points"][0]["games"], 4);
}

TEST_F(RunCommandTest, RerunAfterInterruptPlaysOnlyMissingGamesAndMatches) {
  const std::string cfg =
      Config("series",
             "kind = \"series\"\nseed = 4\npairs = 3\nminutes = 0.2\n"
             "[series]\nhome = \"principle\"\naway = \"simurosot_default\"\n"
             "prefix_pairs = 1\ncompare_paper = true\n");
  const fs::path full = dir_ / "full", cut = dir_ / "cut";
  ASSERT_EQ(
      testing::RunPitchlab("run " + cfg + " --quiet --out " + full.string()).exit_code,
      0);
  // Simulate an interrupt: keep the header and the first 2 games of the stream.
  std::istringstream lines(Read(full / "games.jsonl"));
  std::string line, head;
  for (int i = 0; i < 3 && std::getline(lines, line); ++i) head += line + "\n";
  fs::create_directories(cut);
  std::ofstream(cut / "games.jsonl") << head;
  const auto r = testing::RunPitchlab("run " + cfg + " --quiet --out " + cut.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("4 games played, 2 resumed"), std::string::npos) << r.out;
  for (const char* f : {"games.jsonl", "summary.json", "summary.md"}) {
    EXPECT_EQ(Read(full / f), Read(cut / f)) << f;
  }
  const std::string md = Read(full / "summary.md");
  EXPECT_NE(md.find("| paper: its team |"), std::string::npos) << md;
  EXPECT_NE(md.find("first 1 pairs"), std::string::npos);
}

TEST_F(RunCommandTest, BadConfigStopsBeforeAnyGame) {
  const std::string cfg = Config("bad", "kind = \"series\"\nminuts = 1\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --out " + (dir_ / "o").string(), true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("bad.toml:2:1: unknown key 'minuts'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean 'minutes'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(RunCommandTest, TournamentWritesRatingsPlot) {
  const std::string cfg =
      Config("tour",
             "kind = \"tournament\"\npairs = 1\nminutes = 0.2\n"
             "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n"
             "anchor = \"wall\"\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir_ / "t").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"manifest.json", "games.jsonl", "summary.json", "summary.md",
                        "crosstable.csv", "ratings.svg"}) {
    EXPECT_TRUE(fs::exists(dir_ / "t" / f)) << f;
  }
  const std::string svg = Read(dir_ / "t" / "ratings.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("data-label=\"chaser\""), std::string::npos);
}

TEST_F(RunCommandTest, KeepReplaysKeepsTheSelectedGamesOfEveryKind) {
  const std::string series =
      Config("keep_series",
             "kind = \"series\"\npairs = 2\nminutes = 0.1\nkeep_replays = \"first:3\"\n"
             "[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  const auto a =
      testing::RunPitchlab("run " + series + " --quiet --out " + (dir_ / "s").string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  for (int job = 0; job < 4; ++job) {
    EXPECT_EQ(fs::exists(dir_ / "s" / "replays" /
                         ("job-" + std::to_string(job) + ".pitchreplay")),
              job < 3)
        << job;
  }
  // A kept replay is the game of the stream: same hash.
  const auto replay = testing::RunPitchlab(
      "replay " + (dir_ / "s" / "replays" / "job-1.pitchreplay").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.out;
  std::ifstream games(dir_ / "s" / "games.jsonl");
  std::string line;
  std::getline(games, line);  // header
  std::getline(games, line);  // job 0
  std::getline(games, line);  // job 1
  const std::string hash = nlohmann::json::parse(line)["hash"].get<std::string>();
  EXPECT_NE(replay.out.find(hash), std::string::npos) << replay.out;
  // Deleting a replay and rerunning writes it again without playing any game.
  fs::remove(dir_ / "s" / "replays" / "job-2.pitchreplay");
  const auto again =
      testing::RunPitchlab("run " + series + " --quiet --out " + (dir_ / "s").string());
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(fs::exists(dir_ / "s" / "replays" / "job-2.pitchreplay"));

  const std::string tour = Config(
      "keep_tour",
      "kind = \"tournament\"\npairs = 1\nminutes = 0.1\nkeep_replays = \"jobs:1\"\n"
      "[tournament]\nentrants = [\"chaser\", \"wall\"]\n");
  const auto t =
      testing::RunPitchlab("run " + tour + " --quiet --out " + (dir_ / "t").string());
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_FALSE(fs::exists(dir_ / "t" / "replays" / "job-0.pitchreplay"));
  EXPECT_TRUE(fs::exists(dir_ / "t" / "replays" / "job-1.pitchreplay"));
}

}  // namespace
}  // namespace pitchlab
