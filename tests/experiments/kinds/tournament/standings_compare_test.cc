// Standings beside another run's (experiments/kinds/tournament/standings_compare.h):
// verdicts on hand-made standings, encounters met from the other side, the rank
// correlation, and a compare_with that cannot be compared refused before any game.
#include "experiments/kinds/tournament/standings_compare.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

using nlohmann::ordered_json;
using testing::Contains;
using testing::FreshTestDir;
using testing::RunPitchlab;
using testing::WriteConfig;

ordered_json Rating(const std::string& spec, double elo, double lo, double hi) {
  return {{"spec", spec}, {"elo", elo}, {"elo_ci95", {lo, hi}}};
}

ordered_json Encounter(const std::string& a, const std::string& b, int w, int d, int l,
                       double score, double lo, double hi) {
  return {{"a", a},
          {"b", b},
          {"wins", w},
          {"draws", d},
          {"losses", l},
          {"score", score},
          {"score_ci95", {lo, hi}}};
}

// x (anchor), y, z: y strong and z weak there.
ordered_json There() {
  return {
      {"anchor", "x"},
      {"ratings",
       {Rating("x", 0, 0, 0), Rating("y", 300, 200, 400), Rating("z", -300, -400, -200)}},
      {"encounters",
       {Encounter("x", "y", 1, 2, 17, 0.1, 0.02, 0.2),
        Encounter("x", "z", 9, 2, 9, 0.5, 0.4, 0.6),
        Encounter("y", "z", 20, 0, 0, 1.0, 0.8, 1.0)}}};
}

TEST(StandingsCompare, VerdictsFollowTheIntervals) {
  OtherStandings other{"../there", There(), "the defaults"};
  // Here: y fell below the anchor, z rose past it; x-y met from y's side.
  const ordered_json here = {
      {"anchor", "x"},
      {"ratings",
       {Rating("x", 0, 0, 0), Rating("y", -250, -350, -150), Rating("z", 250, 150, 350)}},
      {"encounters",
       {Encounter("y", "x", 2, 3, 15, 0.17, 0.05, 0.3),  // the other side: x now wins
        Encounter("x", "z", 8, 3, 9, 0.48, 0.38, 0.58),
        Encounter("y", "z", 0, 2, 18, 0.05, 0.0, 0.12)}}};
  MatchConfig firasim;
  firasim.physics = "firasim";  // the label: only the conditions text reads it
  const StandingsComparison c = CompareStandings(here, firasim, other);
  const ordered_json& r = c.json["ratings"];
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0]["spec"], "z");  // here's order: best first
  EXPECT_EQ(r[0]["verdict"], "rises");
  EXPECT_EQ(r[1]["spec"], "x");
  EXPECT_EQ(r[1]["verdict"], "(anchor)");
  EXPECT_EQ(r[2]["verdict"], "falls");
  EXPECT_DOUBLE_EQ(r[2]["change"].get<double>(), -550.0);
  // Rankings y, x, z there and z, x, y here: exactly reversed.
  EXPECT_DOUBLE_EQ(c.json["rank_correlation"]["spearman_rho"].get<double>(), -1.0);
  const ordered_json& e = c.json["encounters"];
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0]["there"], "a wins");  // y-x there is x-y mirrored: y won
  EXPECT_EQ(e[0]["here"], "b wins");
  EXPECT_EQ(e[0]["verdict"], "reversed");
  EXPECT_EQ(e[1]["verdict"], "holds");
  EXPECT_EQ(e[2]["verdict"], "reversed");
  EXPECT_TRUE(Contains(c.markdown, "here under physics = firasim")) << c.markdown;
  EXPECT_TRUE(Contains(c.markdown, "Encounters: 1 hold, 2 reversed")) << c.markdown;
}

TEST(StandingsCompare, TheSameStandingsHoldEverywhere) {
  OtherStandings other{"../there", There(), "the defaults"};
  const StandingsComparison c = CompareStandings(There(), MatchConfig{}, other);
  EXPECT_DOUBLE_EQ(c.json["rank_correlation"]["spearman_rho"].get<double>(), 1.0);
  for (const auto& r : c.json["ratings"]) EXPECT_NE(r["verdict"], "rises");
  for (const auto& e : c.json["encounters"]) EXPECT_EQ(e["verdict"], "holds");
  EXPECT_EQ(c.json["conditions"]["here"], "the defaults");
}

TEST(StandingsCompare, OtherEntrantsOrAnotherAnchorAreRefusedNamingThem) {
  OtherStandings other{"../there", There(), "the defaults"};
  EXPECT_NO_THROW(CheckComparable(other, {"z", "y", "x"}, "x"));
  try {
    CheckComparable(other, {"x", "y", "w"}, "x");
    ADD_FAILURE() << "different entrants accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "w only here")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "z only there")) << e.what();
  }
  EXPECT_THROW(CheckComparable(other, {"x", "y", "z"}, "y"), std::invalid_argument);
}

// End to end: a tiny round robin, then the same under another condition compared with
// it; and a compare_with naming no tournament is refused before its folder is made.
TEST(StandingsCompare, ARunComparesWithAnotherAndABadFolderIsRefusedFirst) {
  const auto dir = FreshTestDir("standings_compare");
  const std::string base =
      "kind = \"tournament\"\nseed = 3\npairs = 1\nminutes = 0.05\n"
      "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n";
  const std::string there = WriteConfig(dir, "there", base);
  ASSERT_EQ(
      RunPitchlab("run " + there + " --out " + (dir / "out_there").string()).exit_code,
      0);
  const std::string here = WriteConfig(
      dir, "here",
      base + "compare_with = \"out_there\"\n[match]\nphysics = \"firasim\"\n");
  const auto r = RunPitchlab("run " + here + " --out " + (dir / "out_here").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out_here" / "comparison.json"));
  std::ifstream md(dir / "out_here" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_TRUE(Contains(text, "## Compared with `out_there`")) << text;
  EXPECT_TRUE(Contains(text, "here under physics = firasim")) << text;

  const std::string bad = WriteConfig(dir, "bad", base + "compare_with = \"nowhere\"\n");
  const auto refused =
      RunPitchlab("run " + bad + " --out " + (dir / "out_bad").string(), true);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_TRUE(Contains(refused.out, "compare_with")) << refused.out;
  EXPECT_TRUE(Contains(refused.out, "summary.json")) << refused.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out_bad"));
}

}  // namespace
}  // namespace pitchlab
