// Opponent pools in tuning: [tune] pool = FILE (read from the config's folder) is the
// run with the pool's opponents and weights listed; pool with opponents is an error;
// `pitchlab tune --against '@FILE;spec'` expands the file in place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "base/text_file.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_space.h"
#include "tests/cli_runner.h"
#include "tests/experiments/tune/tune_test_def.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::RunPitchlab;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string ReadFile(const std::string& path) {
  return ReadTextFile(path, "test output");
}

const char kTuneHead[] =
    "kind = \"tune\"\nseed = 3\npairs = 1\nminutes = 0.2\n[tune]\nstrategy = \"chaser\"\n"
    "params = [\"keeper_line\", \"keeper_reach\"]\npopulation = 3\nbudget_games = 60\n"
    "validation_pairs = 2\n";

const char kPool[] =
    "title = \"cheap\"\n[[opponent]]\nspec = \"idle\"\nweight = 2\n"
    "[[opponent]]\nspec = \"chaser(params=../results/keeper.toml)\"\n";

TEST(TunePool, APoolFileIsTheRunWithItsOpponentsListed) {
  const fs::path dir = testing::FreshTestDir("tune_pool");
  Write(dir / "results" / "keeper.toml", "keeper_line = 0.1\n");
  Write(dir / "pools" / "cheap.toml", kPool);
  fs::create_directories(dir / "exp");
  // The pool is read from the config's folder; its params= path is rebased to it.
  const ExperimentConfig pooled =
      ParseExperimentConfig(std::string(kTuneHead) + "pool = \"../pools/cheap.toml\"\n",
                            (dir / "exp" / "pooled.toml").string());
  ASSERT_EQ(pooled.Section<TuneDef>().opponents.size(), 2u);
  EXPECT_EQ(pooled.Section<TuneDef>().opponents[0].spec, "idle");
  EXPECT_EQ(pooled.Section<TuneDef>().opponents[0].weight, 2.0);
  EXPECT_EQ(pooled.Section<TuneDef>().opponents[1].spec,
            "chaser(params=../results/keeper.toml)");
  EXPECT_EQ(pooled.Section<TuneDef>().opponents[1].weight, 1.0);
  const ExperimentConfig listed = ParseExperimentConfig(
      std::string(kTuneHead) +
          "opponents = [\"idle\", \"chaser(params=../results/keeper.toml)\"]\n"
          "weights = [2.0, 1.0]\n",
      (dir / "exp" / "listed.toml").string());
  EXPECT_EQ(TuneRunJson(testing::FromConfig(pooled)).dump(),
            TuneRunJson(testing::FromConfig(listed)).dump());
  // Played: the same games and files.
  testing::TestTune a = testing::FromConfig(pooled), b = testing::FromConfig(listed);
  a.out_dir = (dir / "a").string();
  b.out_dir = (dir / "b").string();
  for (testing::TestTune* d : {&a, &b}) {
    d->threads = 2;
    d->progress = false;
  }
  const TuneResult ra = RunTune(a), rb = RunTune(b);
  EXPECT_EQ(ReadFile(a.out_dir + "/games.jsonl"), ReadFile(b.out_dir + "/games.jsonl"));
  EXPECT_EQ(ra.summary.dump(), rb.summary.dump());
  EXPECT_EQ(ra.validation["against"][1]["opponent"],
            "chaser(params=../results/keeper.toml)");
}

TEST(TunePool, PoolAndOpponentsTogetherOrABadPoolAreErrorsWithTheirPlace) {
  const fs::path dir = testing::FreshTestDir("tune_pool");
  Write(dir / "pools" / "cheap.toml", "[[opponent]]\nspec = \"idle\"\n");
  Write(dir / "pools" / "bad.toml", "[[opponent]]\nspec = \"idle\"\nweight = -1\n");
  const auto error = [&](const std::string& extra) {
    try {
      ParseExperimentConfig(std::string(kTuneHead) + extra, (dir / "exp.toml").string());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error("pool = \"pools/cheap.toml\"\nopponents = [\"random\"]\n");
  EXPECT_NE(e.find("exp.toml:12:"), std::string::npos) << e;
  EXPECT_NE(e.find("'tune.opponents'"), std::string::npos) << e;
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
  e = error("pool = \"pools/cheap.toml\"\nweights = [2.0]\n");
  EXPECT_NE(e.find("'tune.weights'"), std::string::npos) << e;
  e = error("pool = \"pools/missing.toml\"\n");
  EXPECT_NE(e.find("exp.toml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("'tune.pool'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.toml"), std::string::npos) << e;
  // An error inside the pool names the pool file's own line.
  e = error("pool = \"pools/bad.toml\"\n");
  EXPECT_NE(e.find("'tune.pool'"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:3:"), std::string::npos) << e;
  // Neither: opponents are still required.
  e = error("");
  EXPECT_NE(e.find("opponents"), std::string::npos) << e;
}

TEST(TunePool, AgainstAtFileExpandsThePoolInPlace) {
  const fs::path dir = testing::FreshTestDir("tune_pool");
  Write(dir / "pools" / "cheap.toml",
        "[[opponent]]\nspec = \"idle\"\nweight = 2\n[[opponent]]\nspec = \"random\"\n");
  const std::string out = (dir / "out").string();
  const auto r = RunPitchlab(
      "tune --strategy chaser --tune keeper_line --against 'wall:3;@" +
      (dir / "pools" / "cheap.toml").string() +
      "' --population 3 --budget-games 40 --pairs-per-candidate 1 --minutes 0.2 --seed 2 "
      "--threads 2 --validation-pairs 0 --quiet --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out + "/games.jsonl");
  std::string header;
  std::getline(in, header);
  const auto against = nlohmann::json::parse(header)["run"]["against"];
  ASSERT_EQ(against.size(), 3u) << against.dump();
  EXPECT_EQ(against[0]["spec"], "wall");
  EXPECT_EQ(against[0]["weight"], 3.0);
  EXPECT_EQ(against[1]["spec"], "idle");
  EXPECT_EQ(against[1]["weight"], 2.0);
  EXPECT_EQ(against[2]["spec"], "random");
  EXPECT_EQ(against[2]["weight"], 1.0);
  auto bad = RunPitchlab(
      "tune --strategy chaser --tune keeper_line --against '@' "
      "--budget-games 40",
      true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("--against: '@' names no pool file"), std::string::npos)
      << bad.out;
  bad = RunPitchlab("tune --strategy chaser --tune keeper_line --against '@" +
                        (dir / "nope.toml").string() + "' --budget-games 40",
                    true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("--against: "), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("nope.toml"), std::string::npos) << bad.out;
}

// '@FILE:2' would make ':2' part of the file name: a weight on a pool item is refused
// (the file's weights are used), before any file is read.
TEST(TunePool, AgainstAtFileRefusesAWeight) {
  const fs::path dir = testing::FreshTestDir("tune_pool_weight");
  const std::string file = (dir / "pools" / "cheap.toml").string();
  Write(file, "[[opponent]]\nspec = \"idle\"\nweight = 2\n");
  const auto bad =
      RunPitchlab("tune --strategy chaser --tune keeper_line --against 'wall;@" + file +
                      ":2' --budget-games 40",
                  true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("a pool file takes no ':weight' (the file's weights are used)"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("write '@" + file + "'"), std::string::npos) << bad.out;
  EXPECT_THROW(ParseOpponents("@pools/x.toml:2"), std::invalid_argument);
  EXPECT_THROW(ParseOpponents("@x.toml:"), std::invalid_argument);
  // A colon before the path's last '/' is the path's own.
  const auto ok = ParseOpponents("@c:/pools/x.toml;idle:2");
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[0].spec, "@c:/pools/x.toml");
  EXPECT_EQ(ok[0].weight, 1.0);
  EXPECT_EQ(ok[1].weight, 2.0);
}

}  // namespace
}  // namespace pitchlab
