// What every result folder holds for a reader: games.csv (flat, exact seeds), a numeric
// crosstable.csv, a PNG beside each SVG (or a note without rsvg-convert), and the
// statistics presentation: null for non-finite JSON numbers, a one-sided bound for a
// perfect score, the SPRT's JSON saying what its text says, the tuning summary as
// Markdown tables.
#include <gtest/gtest.h>

#include <cstdlib>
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

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class RunOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("run_outputs"); }
  std::string Config(const std::string& name, const std::string& text) {
    return testing::WriteConfig(dir_, name, text);
  }
  fs::path dir_;
};

const char* kTour =
    "kind = \"tournament\"\nseed = 12345678901234567\npairs = 1\nminutes = 0.1\n"
    "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n";

TEST_F(RunOutputsTest, GamesCsvHasOneFlatRowPerGameWithExactSeeds) {
  const auto r = testing::RunPitchlab("run " + Config("t", kTour) + " --quiet --out " +
                                      (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::vector<std::string> games = Lines(Read(dir_ / "o" / "games.jsonl"));
  const std::vector<std::string> csv = Lines(Read(dir_ / "o" / "games.csv"));
  ASSERT_EQ(csv.size(), games.size());  // header row for header line, one row per game
  EXPECT_EQ(
      csv[0].rfind("job,encounter,pair,side,home,away,seed,home_goals,away_goals,hash,"
                   "forfeit_team,forfeit_tick,forfeit_reason,home.",
                   0),
      0u)
      << csv[0];
  for (std::size_t i = 1; i < games.size(); ++i) {
    const nlohmann::json g = nlohmann::json::parse(games[i]);
    const std::string seed = std::to_string(g["seed"].get<std::uint64_t>());
    const std::string start = std::to_string(g["job"].get<int>()) + "," +
                              std::to_string(g["encounter"].get<int>()) + "," +
                              std::to_string(g["pair"].get<int>()) + "," +
                              std::to_string(g["side"].get<int>()) + "," +
                              g["home"].get<std::string>() + "," +
                              g["away"].get<std::string>() + "," + seed + "," +
                              std::to_string(g["score"][0].get<int>()) + "," +
                              std::to_string(g["score"][1].get<int>()) + "," +
                              g["hash"].get<std::string>() + ",,,,";
    EXPECT_EQ(csv[i].rfind(start, 0), 0u) << csv[i] << "\n" << start;
    EXPECT_EQ(std::count(csv[i].begin(), csv[i].end(), ','),
              std::count(csv[0].begin(), csv[0].end(), ','));
  }
  // The crosstable: numeric columns, one row per entrant and opponent.
  const std::vector<std::string> cross = Lines(Read(dir_ / "o" / "crosstable.csv"));
  ASSERT_EQ(cross.size(), 7u);
  EXPECT_EQ(cross[0], "entrant,opponent,wins,draws,losses,points,games");
  for (std::size_t i = 1; i < cross.size(); ++i) {
    EXPECT_EQ(cross[i].substr(cross[i].size() - 2), ",2") << cross[i];
    EXPECT_EQ(cross[i].find('-'), std::string::npos) << cross[i];
  }
}

TEST_F(RunOutputsTest, PngBesideEverySvgOrOneNoteWithoutTheTool) {
  const std::string cfg = Config("t", kTour);
  const auto a = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir_ / "a").string(), true);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  }
  const std::string png = Read(dir_ / "a" / "ratings.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto manifest = nlohmann::json::parse(Read(dir_ / "a" / "manifest.json"));
  const auto& files = manifest["files"];
  EXPECT_NE(std::find(files.begin(), files.end(), "ratings.png"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), "games.csv"), files.end());
  // Same SVG, same PNG bytes.
  const auto b =
      testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir_ / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  EXPECT_EQ(png, Read(dir_ / "b" / "ratings.png"));
  // Without the tool on PATH: the SVG alone and one note.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  const auto c = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir_ / "c").string(), true);
  setenv("PATH", path.c_str(), 1);
  ASSERT_EQ(c.exit_code, 0) << c.out;
  EXPECT_TRUE(fs::exists(dir_ / "c" / "ratings.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "c" / "ratings.png"));
  const std::size_t note = c.out.find("rsvg-convert is not installed");
  ASSERT_NE(note, std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("rsvg-convert is not installed", note + 1), std::string::npos);
}

TEST_F(RunOutputsTest, APngThatCannotBeWrittenFailsTheRun) {
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
  }
  const std::string cfg = Config("t", kTour);
  // A folder where ratings.png goes: its write fails as a full disk's would. The run
  // must say so and fail, not warn and exit 0.
  fs::create_directories(dir_ / "w" / "ratings.png");
  const auto r = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir_ / "w").string(), true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("pitchlab: error:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir_ / "w" / "ratings.png").string()), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_directory(dir_ / "w" / "ratings.png"));  // nothing replaced
  EXPECT_FALSE(fs::exists(dir_ / "w" / "manifest.json"));     // the run did not finish
  // The same folder once the way is clear: the run completes, games resumed.
  fs::remove(dir_ / "w" / "ratings.png");
  const auto again = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir_ / "w").string(), true);
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(Read(dir_ / "w" / "ratings.png").substr(1, 3), "PNG");
}

TEST_F(RunOutputsTest, PerfectScoreGivesOneSidedBoundAndNullNotInf) {
  // chaser, not principle: against a team that never moves, principle drives the ball
  // through the standing goalkeeper, and nearly every such goal is disallowed.
  const std::string cfg = Config("s",
                                 "kind = \"series\"\nseed = 3\npairs = 2\nminutes = 2.0\n"
                                 "[series]\nhome = \"chaser\"\naway = \"idle\"\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string json = Read(dir_ / "o" / "summary.json");
  EXPECT_EQ(json.find("\"inf\""), std::string::npos) << json;
  EXPECT_EQ(json.find("\"-inf\""), std::string::npos) << json;
  const auto all = nlohmann::json::parse(json)["series"]["all"];
  ASSERT_EQ(all["wins"], 4) << all.dump(2);
  EXPECT_TRUE(all["elo"].is_null());
  EXPECT_EQ(all["elo_bound"]["side"], ">=");
  // 4 games all won: score >= 0.05^(1/4) = 0.4729, Elo >= -18.8.
  EXPECT_NEAR(all["elo_bound"]["elo"].get<double>(), -18.84, 0.05);
  const std::string md = Read(dir_ / "o" / "summary.md");
  EXPECT_NE(md.find("≥ -19 (one-sided 95%)"), std::string::npos) << md;
}

TEST_F(RunOutputsTest, PrefixOfAllPairsIsNotRepeated) {
  const std::string cfg =
      Config("p",
             "kind = \"series\"\npairs = 1\nminutes = 0.1\n[series]\nhome = \"chaser\"\n"
             "away = \"wall\"\nprefix_pairs = 1\ncompare_paper = true\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string md = Read(dir_ / "o" / "summary.md");
  EXPECT_EQ(md.find("## The paper's size"), std::string::npos) << md;
  EXPECT_EQ(md.find("(first 1 pairs)"), std::string::npos) << md;
  EXPECT_NE(md.find("are all of this run's pairs"), std::string::npos) << md;
  EXPECT_NE(md.find("## All 1 pairs"), std::string::npos) << md;
}

TEST_F(RunOutputsTest, SprtJsonSaysUndecidedAsItsTextDoes) {
  const std::string cfg =
      Config("p",
             "kind = \"sprt\"\nseed = 1\npairs = 1\nminutes = 0.1\n"
             "[sprt]\ncandidate = \"chaser\"\nbaseline = \"wall\"\nelo0 = 0\nelo1 = 5\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto s = nlohmann::json::parse(Read(dir_ / "o" / "summary.json"));
  EXPECT_EQ(s["sprt"]["sprt"]["result"], "undecided") << s.dump(2);
  EXPECT_NE(Read(dir_ / "o" / "summary.md").find("undecided (maximum reached)"),
            std::string::npos);
  // No number printed to 16 digits.
  for (const std::string& line : Lines(r.out)) {
    if (line.rfind("Elo ", 0) == 0) {
      EXPECT_LT(line.size(), 40u) << line;
    }
  }
}

TEST_F(RunOutputsTest, TuningSummaryIsMarkdownNotRawJson) {
  const std::string cfg =
      Config("tune",
             "kind = \"tune\"\nseed = 5\npairs = 1\nminutes = 0.1\n"
             "[tune]\nparams = [\"k1\"]\nopponents = [\"wall\"]\npopulation = 3\n"
             "budget_games = 24\nvalidation_pairs = 2\n");
  const auto r = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir_ / "o").string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string md = Read(dir_ / "o" / "summary.md");
  EXPECT_EQ(md.find("```json"), std::string::npos) << md;
  EXPECT_NE(md.find("| opponent | weight | best | start | difference | improved |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| pairs | pentanomial | score | Elo | LOS | SPRT |"),
            std::string::npos)
      << md;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "games.csv"));
  // The convergence legend is whole, not cut at its 24 characters.
  const std::string svg = Read(dir_ / "o" / "convergence.svg");
  EXPECT_NE(svg.find(">recommended, 95% band<"), std::string::npos);
  EXPECT_NE(svg.find(">best of the batch<"), std::string::npos);
  const auto v = nlohmann::json::parse(Read(dir_ / "o" / "validation.json"));
  EXPECT_NE(v["head_to_head"]["sprt"]["status"], "continue");
}

TEST_F(RunOutputsTest, NamesLabelEntrantsWithoutChangingTheGames) {
  const std::string plain = Config("plain", kTour);
  const std::string named =
      Config("named",
             "kind = \"tournament\"\nseed = 12345678901234567\npairs = 1\nminutes = 0.1\n"
             "[tournament]\nentrants = [\"chaser(name=runner)\", \"wall\", "
             "\"idle(name=still)\"]\n");
  const auto a =
      testing::RunPitchlab("run " + plain + " --quiet --out " + (dir_ / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  const auto b =
      testing::RunPitchlab("run " + named + " --quiet --out " + (dir_ / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  // The same games, line for line (header included), and the same flat table.
  EXPECT_EQ(Read(dir_ / "a" / "games.jsonl"), Read(dir_ / "b" / "games.jsonl"));
  EXPECT_EQ(Read(dir_ / "a" / "games.csv"), Read(dir_ / "b" / "games.csv"));
  const auto s = nlohmann::json::parse(Read(dir_ / "b" / "summary.json"))["tournament"];
  bool found = false;
  for (const auto& r : s["ratings"]) {
    if (r["spec"] == "chaser") {
      EXPECT_EQ(r["name"], "runner");
      found = true;
    }
    if (r["spec"] == "wall") {
      EXPECT_FALSE(r.contains("name"));
    }
  }
  EXPECT_TRUE(found) << s.dump(2);
  EXPECT_EQ(s["encounters"][0]["a"], "chaser");
  EXPECT_EQ(s["encounters"][0]["a_name"], "runner");
  const std::string md = Read(dir_ / "b" / "summary.md");
  EXPECT_NE(md.find("| `runner` |"), std::string::npos) << md;
  EXPECT_NE(md.find("- `still` = `idle`"), std::string::npos) << md;
  EXPECT_NE(Read(dir_ / "b" / "ratings.svg").find("data-label=\"runner\""),
            std::string::npos);
  EXPECT_NE(Read(dir_ / "b" / "crosstable.csv").find("runner,wall,"), std::string::npos);
  // A sweep's plots name an opponent by its name= too; its games record the spec.
  const std::string sweep = Config(
      "sweep",
      "kind = \"sweep\"\npairs = 1\nminutes = 0.1\n[sweep]\nstrategy = \"principle\"\n"
      "opponents = [\"wall(name=w)\"]\n[[sweep.params]]\nname = \"k1\"\nmin = 0.0\n"
      "max = 1.0\ncount = 2\n");
  const auto sw =
      testing::RunPitchlab("run " + sweep + " --quiet --out " + (dir_ / "s").string());
  ASSERT_EQ(sw.exit_code, 0) << sw.out;
  EXPECT_NE(Read(dir_ / "s" / "goal_diff.svg").find("vs w<"), std::string::npos);
  EXPECT_EQ(Read(dir_ / "s" / "games.jsonl").find("name=w"), std::string::npos);
  // Two entrants with one name are refused before any game.
  const std::string twice =
      Config("twice",
             "kind = \"tournament\"\n[tournament]\nentrants = [\"chaser(name=x)\", "
             "\"wall(name=x)\"]\n");
  const auto c =
      testing::RunPitchlab("run " + twice + " --out " + (dir_ / "c").string(), true);
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.out.find("have the same name 'x'"), std::string::npos) << c.out;
}

}  // namespace
}  // namespace pitchlab
