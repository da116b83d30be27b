// Opponent pools: the file format, its errors (file:line, key, what is allowed), paths
// read from the pool's folder and rebased to the naming config's, and a sweep played
// against a pool equal to the same sweep with the opponents and weights listed.
#include "experiments/config/opponent_pool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string ErrorOf(const std::string& path, const std::string& base) {
  try {
    ReadOpponentPool(path, base);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OpponentPool, ReadsWeightedSpecsInFileOrder) {
  const fs::path dir = testing::FreshTestDir("opponent_pool");
  Write(dir / "pools" / "p.toml",
        "title = \"two\"\n[[opponent]]\nspec = \"chaser\"\nweight = 3\n"
        "[[opponent]]\nspec = \"wall(keeper_line=0.1)\"\n");
  const OpponentPool pool = ReadOpponentPool("pools/p.toml", dir.string());
  EXPECT_EQ(pool.title, "two");
  ASSERT_EQ(pool.opponents.size(), 2u);
  EXPECT_EQ(pool.opponents[0].spec, "chaser");
  EXPECT_EQ(pool.opponents[0].weight, 3.0);
  EXPECT_EQ(pool.opponents[1].spec, "wall(keeper_line=0.1)");
  EXPECT_EQ(pool.opponents[1].weight, 1.0);
}

TEST(OpponentPool, ParamsFilesAreReadFromThePoolsFolderAndRebased) {
  const fs::path dir = testing::FreshTestDir("opponent_pool");
  Write(dir / "results" / "best.toml", "keeper_line = 0.1\n");
  Write(dir / "pools" / "p.toml",
        "[[opponent]]\nspec = \"chaser(params=../results/best.toml)\"\n");
  // Named from dir/experiments: the spec reads the same file from there.
  fs::create_directories(dir / "experiments");
  const OpponentPool pool =
      ReadOpponentPool("../pools/p.toml", (dir / "experiments").string());
  ASSERT_EQ(pool.opponents.size(), 1u);
  EXPECT_EQ(pool.opponents[0].spec, "chaser(params=../results/best.toml)");
  // Named from dir itself.
  EXPECT_EQ(ReadOpponentPool("pools/p.toml", dir.string()).opponents[0].spec,
            "chaser(params=results/best.toml)");
  EXPECT_EQ(RebaseSpecPaths("chaser(params=a/b.toml,keeper_line=0.1)", "/x/y", "/x/z"),
            "chaser(params=../y/a/b.toml,keeper_line=0.1)");
  EXPECT_EQ(RebaseSpecPaths("chaser(params=/abs/b.toml)", "/x/y", "/x/z"),
            "chaser(params=/abs/b.toml)");
  EXPECT_EQ(RebaseSpecPaths("chaser( keeper_line = 0.1 )", "/x/y", "/x/z"),
            "chaser( keeper_line = 0.1 )");  // nothing to rebase: kept as written
}

TEST(OpponentPool, ErrorsNameTheFileTheKeyAndWhatIsAllowed) {
  const fs::path dir = testing::FreshTestDir("opponent_pool");
  const std::string base = dir.string();
  EXPECT_TRUE(
      testing::Contains(ErrorOf("missing.toml", base), "pool file 'missing.toml'"));
  Write(dir / "empty.toml", "title = \"x\"\n");
  EXPECT_TRUE(
      testing::Contains(ErrorOf("empty.toml", base), "at least one [[opponent]]"));
  Write(dir / "weight.toml", "[[opponent]]\nspec = \"chaser\"\nweight = -1\n");
  const std::string w = ErrorOf("weight.toml", base);
  EXPECT_TRUE(testing::Contains(w, "weight.toml:3:")) << w;
  EXPECT_TRUE(testing::Contains(w, "opponent[0].weight")) << w;
  Write(dir / "spec.toml", "[[opponent]]\nspec = \"chaserr\"\n");
  const std::string s = ErrorOf("spec.toml", base);
  EXPECT_TRUE(testing::Contains(s, "spec.toml:2:")) << s;
  EXPECT_TRUE(testing::Contains(s, "did you mean 'chaser'")) << s;
  Write(dir / "key.toml", "[[opponent]]\nspec = \"chaser\"\nwieght = 2\n");
  EXPECT_TRUE(testing::Contains(ErrorOf("key.toml", base), "did you mean 'weight'"));
  Write(dir / "twice.toml",
        "[[opponent]]\nspec = \"chaser\"\n[[opponent]]\nspec = \"chaser\"\n");
  EXPECT_TRUE(testing::Contains(ErrorOf("twice.toml", base), "the same name 'chaser'"));
  Write(dir / "bad.toml", "[[opponent]\n");
  EXPECT_TRUE(testing::Contains(ErrorOf("bad.toml", base), "invalid TOML"));
}

std::string Sweep(const std::string& opponents) {
  return "kind = \"sweep\"\nseed = 9\npairs = 2\nminutes = 0.1\n[sweep]\n"
         "strategy = \"chaser\"\n" +
         opponents +
         "\ndesign = \"grid\"\n"
         "[[sweep.params]]\nname = \"keeper_line\"\nvalues = [0.02, 0.1]\nmark = 0.05\n";
}

TEST(OpponentPool, ASweepAgainstAPoolPlaysTheListedSweepsGamesAndPoolsByWeight) {
  const fs::path dir = testing::FreshTestDir("opponent_pool");
  Write(dir / "pools" / "p.toml",
        "[[opponent]]\nspec = \"wall\"\nweight = 3\n[[opponent]]\nspec = \"idle\"\n");
  const std::string a = testing::WriteConfig(dir, "a", Sweep("pool = \"pools/p.toml\""));
  const std::string b = testing::WriteConfig(
      dir, "b", Sweep("opponents = [\"wall\", \"idle\"]\nweights = [3, 1]"));
  for (const auto& [cfg, out] : {std::pair{a, "oa"}, std::pair{b, "ob"}}) {
    const auto r =
        testing::RunPitchlab("run " + cfg + " --quiet --out " + (dir / out).string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  EXPECT_EQ(ReadTextFile((dir / "oa" / "games.jsonl").string(), "t"),
            ReadTextFile((dir / "ob" / "games.jsonl").string(), "t"));
  const auto j =
      nlohmann::json::parse(ReadTextFile((dir / "oa" / "summary.json").string(), "t"));
  const auto& s = j["sweep"];
  ASSERT_TRUE(s.contains("pooled")) << j.dump().substr(0, 400);
  // Pooled = 0.75 wall + 0.25 idle, per point.
  for (int p = 0; p < 2; ++p) {
    double wall = 0, idle = 0;
    for (const auto& row : s["points"]) {
      if (row["point"] != p) continue;
      (row["opponent"] == "wall" ? wall : idle) = row["goal_diff"].get<double>();
    }
    EXPECT_NEAR(s["pooled"][p]["goal_diff"]["value"].get<double>(),
                0.75 * wall + 0.25 * idle, 1e-12);
  }
  EXPECT_EQ(s["pool"], "pools/p.toml");
  ASSERT_EQ(s["best"].size(), 1u);
  EXPECT_EQ(s["best"][0]["mark"], 0.05);
  const std::string md = ReadTextFile((dir / "oa" / "summary.md").string(), "t");
  EXPECT_TRUE(testing::Contains(md, "## vs the pool (weighted)")) << md;
  EXPECT_TRUE(testing::Contains(md, "`wall` 0.75, `idle` 0.25")) << md;
  const std::string svg = ReadTextFile((dir / "oa" / "goal_diff.svg").string(), "t");
  EXPECT_TRUE(testing::Contains(svg, "class=\"mark\"")) << svg.substr(0, 300);
  EXPECT_TRUE(testing::Contains(svg, "vs the pool (weighted)"));

  const std::string both = testing::WriteConfig(
      dir, "c", Sweep("pool = \"pools/p.toml\"\nopponents = [\"wall\"]"));
  const auto r = testing::RunPitchlab(
      "run " + both + " --quiet --out " + (dir / "oc").string(), true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(testing::Contains(r.out, "either as a pool file (pool) or as opponents"))
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "oc" / "games.jsonl"));
}

}  // namespace
}  // namespace pitchlab
