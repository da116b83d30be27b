// Paths in a config are read from the config file's folder (ExperimentConfig::base_dir,
// strategies/core/registry.h): a params= file beside a config is found whatever the
// current directory and the run's records are byte for byte the same from anywhere; an
// absolute path works; a command-line spec is read from the current directory; a
// --set value from the config's folder; a file not found is named as tried, with the
// path to write; the committed configs load from another directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "base/text_file.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/series/series_section.h"
#include "experiments/tournament/tournament.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::Contains;

const char* kSeries =
    "kind = \"series\"\nseed = 3\npairs = 1\nminutes = 0.05\n"
    "[series]\nhome = \"chaser(params=p.toml)\"\naway = \"wall\"\n";

// DIR/cfg/series.toml naming p.toml, which is beside it (DIR/cfg/p.toml).
fs::path SeriesBesideItsParams() {
  const fs::path dir = testing::FreshTestDir("ConfigPaths");
  fs::create_directories(dir / "cfg");
  std::ofstream(dir / "cfg" / "p.toml") << "keeper_line = 0.08\nkick_speed = 2.0\n";
  testing::WriteConfig(dir / "cfg", "series", kSeries);
  return dir;
}

std::string Read(const fs::path& p) { return ReadTextFile(p.string(), "output"); }

TEST(ConfigPaths, AParamsFileBesideTheConfigIsReadWhereverTheRunStarts) {
  const fs::path dir = SeriesBesideItsParams();
  const std::string cfg = (dir / "cfg" / "series.toml").string();
  const auto a = testing::RunPitchlab(
      "run " + cfg + " --quiet --threads 1 --out " + (dir / "a").string(), true,
      dir.string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  const auto b = testing::RunPitchlab(
      "run " + cfg + " --quiet --threads 1 --out " + (dir / "b").string(), true, "/");
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const auto c = testing::RunPitchlab(
      "run series.toml --quiet --threads 1 --out " + (dir / "c").string(), true,
      (dir / "cfg").string());
  ASSERT_EQ(c.exit_code, 0) << c.out;

  const std::string games = Read(dir / "a" / "games.jsonl");
  EXPECT_EQ(games, Read(dir / "b" / "games.jsonl"));
  EXPECT_EQ(games, Read(dir / "c" / "games.jsonl"));
  EXPECT_EQ(Read(dir / "a" / "summary.json"), Read(dir / "b" / "summary.json"));
  EXPECT_EQ(Read(dir / "a" / "summary.json"), Read(dir / "c" / "summary.json"));
  // The spec as written, the file's values resolved, no folder anywhere in the records.
  EXPECT_TRUE(Contains(games, "\"chaser(params=p.toml)\"")) << games.substr(0, 2000);
  EXPECT_TRUE(Contains(games, "keeper_line=0.08,")) << games.substr(0, 2000);
  EXPECT_FALSE(Contains(games, dir.string())) << games.substr(0, 2000);
  const auto ma = nlohmann::json::parse(Read(dir / "a" / "manifest.json"));
  const auto mc = nlohmann::json::parse(Read(dir / "c" / "manifest.json"));
  EXPECT_EQ(ma["config"], mc["config"]);
  EXPECT_FALSE(Contains(ma["config"].dump(), dir.string())) << ma["config"].dump();
}

// A library beside the config: the run reads it from there, and `pitchlab verify OUT`
// plays its games again reading it from there too (the manifest's "specs_folder"),
// whatever the current directory.
TEST(ConfigPaths, VerifyReadsALibraryWhereTheRunDid) {
  const fs::path dir = testing::FreshTestDir("ConfigPathsVerify");
  fs::create_directories(dir / "cfg");
  fs::copy_file(PITCHLAB_EXAMPLE_PLUGIN_SO, dir / "cfg" / "team.so");
  const std::string cfg =
      testing::WriteConfig(dir / "cfg", "series",
                           "kind = \"series\"\nseed = 3\npairs = 1\nminutes = 0.05\n"
                           "[series]\nhome = \"plugin(lib=team.so)\"\naway = \"wall\"\n");
  const fs::path out = dir / "runs" / "lib";
  const auto run = testing::RunPitchlab(
      "run " + cfg + " --quiet --threads 1 --out " + out.string(), true, dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto m = nlohmann::json::parse(Read(out / "manifest.json"));
  EXPECT_EQ(m["specs_folder"], "../../cfg");
  const auto v = testing::RunPitchlab("verify " + out.string() + " --games 2", true, "/");
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_TRUE(Contains(v.out, "played again: 2 game(s)")) << v.out;
}

TEST(ConfigPaths, TheLoaderResolvesAgainstTheConfigsFolder) {
  const fs::path dir = SeriesBesideItsParams();
  const ExperimentConfig c = LoadExperimentConfig((dir / "cfg" / "series.toml").string());
  EXPECT_EQ(c.base_dir, fs::absolute(dir / "cfg").lexically_normal().string());
  EXPECT_EQ(c.Section<SeriesSection>().home, "chaser(params=p.toml)");
  const nlohmann::ordered_json j = ResolvedConfigJson(c);
  ASSERT_TRUE(j["resolved"].contains("chaser(params=p.toml)")) << j.dump();
  EXPECT_TRUE(Contains(j["resolved"]["chaser(params=p.toml)"].get<std::string>(),
                       "kick_speed=2,"))
      << j.dump();
  // The same text parsed as a config elsewhere reads p.toml from there: not found.
  EXPECT_THROW(ParseExperimentConfig(kSeries, (dir / "series.toml").string()),
               std::invalid_argument);
}

TEST(ConfigPaths, AnAbsolutePathInAConfigIsUsedAsItIs) {
  const fs::path dir = testing::FreshTestDir("ConfigPaths");
  fs::create_directories(dir / "elsewhere");
  const fs::path params = dir / "elsewhere" / "p.toml";
  std::ofstream(params) << "kick_speed = 2.0\n";
  std::string text = kSeries;
  text.replace(text.find("p.toml"), 6, params.string());
  const std::string cfg = testing::WriteConfig(dir, "abs", text);
  const auto r = testing::RunPitchlab(
      "run " + cfg + " --quiet --out " + (dir / "out").string(), true, "/");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(
      Contains(Read(dir / "out" / "games.jsonl"), "chaser(params=" + params.string()));
}

TEST(ConfigPaths, ACommandLineSpecIsReadFromTheCurrentDirectory) {
  const fs::path dir = SeriesBesideItsParams();
  const std::string args =
      "match --home 'chaser(params=p.toml)' --away wall --minutes 0.05";
  const auto here = testing::RunPitchlab(args, true, (dir / "cfg").string());
  EXPECT_EQ(here.exit_code, 0) << here.out;
  const auto above = testing::RunPitchlab(args, true, dir.string());
  EXPECT_EQ(above.exit_code, 1) << above.out;
  EXPECT_TRUE(Contains(above.out, "cannot read params file 'p.toml'")) << above.out;
}

TEST(ConfigPaths, ASetValueIsReadFromTheConfigsFolderLikeTheKeyItReplaces) {
  const fs::path dir = SeriesBesideItsParams();
  // Run from "/": p.toml is only in the config's folder.
  const auto ok = testing::RunPitchlab(
      "run " + (dir / "cfg" / "series.toml").string() +
          " --quiet --set 'series.away=chaser(params=p.toml,kick_speed=1.5)' --out " +
          (dir / "ok").string(),
      true, "/");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_TRUE(
      Contains(Read(dir / "ok" / "games.jsonl"), "chaser(params=p.toml,kick_speed=1.5)"));
}

TEST(ConfigPaths, AParamsFileNotFoundIsNamedAsTriedWithThePathToWrite) {
  const fs::path dir = testing::FreshTestDir("ConfigPaths");
  fs::create_directories(dir / "sub");
  fs::create_directories(dir / "p");
  std::ofstream(dir / "p" / "best.toml") << "k1 = 0.8\n";
  const std::string cfg =
      testing::WriteConfig(dir / "sub", "cfg",
                           "kind = \"tournament\"\n[tournament]\n"
                           "entrants = [\"principle(params=p/best.toml)\", \"wall\"]\n");
  const auto r =
      testing::RunPitchlab("run " + cfg + " --out " + (dir / "o").string(), true, "/");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.out, cfg + ":3:")) << r.out;
  EXPECT_TRUE(Contains(r.out, "cannot read params file '" +
                                  (dir / "sub" / "p" / "best.toml").string() + "'"))
      << r.out;
  EXPECT_TRUE(
      Contains(r.out, "a relative path in a config is read from the config's folder '" +
                          (dir / "sub").string() + "'"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "the file is '" + (dir / "p" / "best.toml").string() +
                                  "': write params=../p/best.toml"))
      << r.out;
}

TEST(ConfigPaths, EveryCommittedConfigLoadsFromAnotherDirectory) {
  // The test runs in the build tree, not the repository root; round_robin.toml names
  // the tuned parameters as ../results/tune_principle/best.toml.
  const fs::path experiments = fs::path(PITCHLAB_SOURCE_DIR) / "experiments";
  ASSERT_NE(fs::current_path(), fs::path(PITCHLAB_SOURCE_DIR));
  int configs = 0;
  for (const auto& entry : fs::directory_iterator(experiments)) {
    if (entry.path().extension() != ".toml") continue;
    ++configs;
    EXPECT_NO_THROW(LoadExperimentConfig(entry.path().string())) << entry.path();
  }
  EXPECT_GE(configs, 5);
  const ExperimentConfig rr =
      LoadExperimentConfig((experiments / "round_robin.toml").string());
  EXPECT_EQ(rr.Section<TournamentDef>().entrants.at(1),
            "principle(params=../results/tune_principle/best.toml)");
}

}  // namespace
}  // namespace pitchlab
