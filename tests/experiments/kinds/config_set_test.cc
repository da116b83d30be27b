// `pitchlab run --set KEY=VALUE` / `--seed N` over any config key, and the quick look
// (`--pairs` smaller than the file's) shrinking a tuning run's budgets with the pairs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "base/text_file.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/tournament/tournament.h"
#include "experiments/tune/tune.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

const char* kTour =
    "kind = \"tournament\"\nseed = 2\npairs = 3\nminutes = 0.1\n"
    "[tournament]\nentrants = [\"chaser\", \"wall\", \"idle\"]\n";

const char* kTune =
    "kind = \"tune\"\npairs = 4\nminutes = 0.1\n"
    "[tune]\nparams = [\"k1\"]\nopponents = [\"wall\"]\nbudget_games = 400\n"
    "reeval_pairs = 8\nvalidation_pairs = 40\n";

ExperimentConfig Parse(const std::string& text, ConfigOverrides o) {
  return ParseExperimentConfig(text, "exp.toml", o);
}

std::string ErrorOf(const std::string& text, ConfigOverrides o) {
  try {
    Parse(text, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigSet, ReplacesTopLevelSectionAndMatchKeys) {
  ConfigOverrides o;
  o.set = {"seed=7", "tournament.entrants=[\"chaser\", \"idle\"]",
           "match.camera.position_noise=0.002", "title=plain words"};
  const ExperimentConfig c = Parse(kTour, o);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.Section<TournamentDef>().entrants,
            (std::vector<std::string>{"chaser", "idle"}));
  EXPECT_DOUBLE_EQ(c.match.camera.position_noise, 0.002);
  EXPECT_EQ(c.title, "plain words");  // not a TOML value: taken as a string
  EXPECT_EQ(c.pairs, 3);
}

TEST(ConfigSet, SameAsTheFileSayingIt) {
  ConfigOverrides o;
  o.set = {"seed=7"};
  std::string edited = kTour;
  edited.replace(edited.find("seed = 2"), 8, "seed = 7");
  EXPECT_EQ(ResolvedConfigJson(Parse(kTour, o)), ResolvedConfigJson(Parse(edited, {})));
}

TEST(ConfigSet, BadValuesAreCheckedLikeTheFilesAndNameTheFlag) {
  ConfigOverrides o;
  o.set = {"pairs=0"};
  std::string e = ErrorOf(kTour, o);
  EXPECT_NE(e.find("--set pairs"), std::string::npos) << e;
  EXPECT_NE(e.find("'pairs'"), std::string::npos) << e;
  o.set = {"tournament.entrant=[\"chaser\"]"};
  e = ErrorOf(kTour, o);
  EXPECT_NE(e.find("unknown key 'tournament.entrant'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'entrants'"), std::string::npos) << e;
  o.set = {"seed"};
  e = ErrorOf(kTour, o);
  EXPECT_NE(e.find("must be KEY=VALUE"), std::string::npos) << e;
  o.set = {"pairs.x=1"};
  e = ErrorOf(kTour, o);
  EXPECT_NE(e.find("'pairs' of key 'pairs.x' is not a table"), std::string::npos) << e;
  // The file is checked as it is, whatever --set replaces.
  o.set = {"pairs=2"};
  e = ErrorOf(
      "kind = \"series\"\npairs = 0\n[series]\nhome = \"chaser\"\naway = \"wall\"\n", o);
  EXPECT_NE(e.find("exp.toml:2:"), std::string::npos) << e;
}

TEST(ConfigQuickLook, PairsShrinkTheTuningBudgets) {
  ConfigOverrides o;
  o.pairs = 1;
  const ExperimentConfig c = Parse(kTune, o);
  EXPECT_EQ(c.pairs, 1);
  EXPECT_EQ(c.Section<TuneDef>().budget_games, 100);
  EXPECT_EQ(c.Section<TuneDef>().reeval_pairs, 2);
  EXPECT_EQ(c.Section<TuneDef>().validation_pairs, 10);
  // --set wins over the scaling; larger --pairs scale nothing.
  o.set = {"tune.validation_pairs=3"};
  EXPECT_EQ(Parse(kTune, o).Section<TuneDef>().validation_pairs, 3);
  EXPECT_EQ(Parse(kTune, o).Section<TuneDef>().budget_games, 100);
  ConfigOverrides more;
  more.pairs = 8;
  EXPECT_EQ(Parse(kTune, more).Section<TuneDef>().budget_games, 400);
  EXPECT_EQ(Parse(kTune, more).Section<TuneDef>().validation_pairs, 40);
}

TEST(ConfigSet, RunCommandTakesSetAndSeed) {
  const fs::path dir = fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "ConfigSetRunCommand";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cfg = dir / "tour.toml";
  std::ofstream(cfg) << kTour;
  const auto a = testing::RunPitchlab("run " + cfg.string() +
                                      " --quiet --seed 5 --set pairs=1 --out " +
                                      (dir / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.out;
  const auto b = testing::RunPitchlab("run " + cfg.string() +
                                      " --quiet --set seed=5 --pairs 1 --out " +
                                      (dir / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const std::string sa = ReadTextFile((dir / "a" / "summary.json").string(), "summary");
  EXPECT_EQ(sa, ReadTextFile((dir / "b" / "summary.json").string(), "summary"));
  const auto m =
      nlohmann::json::parse(ReadTextFile((dir / "a" / "manifest.json").string(), "m"));
  EXPECT_EQ(m["config"]["seed"], 5);
  const auto bad = testing::RunPitchlab(
      "run " + cfg.string() + " --quiet --set tournament.anchor=nobody --out " +
          (dir / "c").string(),
      true);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("--set tournament.anchor"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir / "c" / "games.jsonl"));
}

TEST(ConfigSet, SeedsRunOneFolderPerSeedAndACombinedSummary) {
  const fs::path dir = fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "ConfigSetSeeds";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cfg = dir / "tour.toml";
  std::ofstream(cfg) << kTour;
  const auto r = testing::RunPitchlab("run " + cfg.string() +
                                      " --quiet --pairs 1 --seeds 4,9 --out " +
                                      (dir / "multi").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto one =
      testing::RunPitchlab("run " + cfg.string() + " --quiet --pairs 1 --seed 9 --out " +
                           (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.out;
  for (const char* f : {"games.jsonl", "summary.json", "summary.md", "crosstable.csv"}) {
    EXPECT_EQ(ReadTextFile((dir / "multi" / "seed-9" / f).string(), "a"),
              ReadTextFile((dir / "one" / f).string(), "b"))
        << f;
  }
  EXPECT_TRUE(fs::exists(dir / "multi" / "seed-4" / "summary.md"));
  const std::string md = ReadTextFile((dir / "multi" / "seeds.md").string(), "seeds.md");
  EXPECT_NE(md.find("| entrant | Elo, seed 4 | Elo, seed 9 |"), std::string::npos) << md;
  const auto j =
      nlohmann::json::parse(ReadTextFile((dir / "multi" / "seeds.json").string(), "j"));
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["seed"], 9);
  EXPECT_EQ(j["runs"][1]["folder"], "seed-9");
  EXPECT_TRUE(j["runs"][0]["headline"].contains("chaser"));
  const auto dup = testing::RunPitchlab(
      "run " + cfg.string() + " --seeds 4,4 --out " + (dir / "dup").string(), true);
  EXPECT_EQ(dup.exit_code, 1);
  EXPECT_NE(dup.out.find("seed 4 is given twice"), std::string::npos) << dup.out;
}

TEST(ConfigSet, SeedsWithAnEmptyOrBadItemAreRefusedBeforeAnyGame) {
  const fs::path dir = fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "ConfigSetSeedsBad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cfg = dir / "tour.toml";
  std::ofstream(cfg) << kTour;
  const std::pair<const char*, const char*> cases[] = {
      {"1,,2", "--seeds: '1,,2' has an empty item, item 2 (seeds are separated by ',')"},
      {"1,", "--seeds: '1,' has an empty item, item 2"},
      {",", "--seeds: ',' has an empty item, item 1"},
      {"1,x", "--seeds: seed 'x' must be a whole number from 0 to"},
      {"3,03", "--seeds: seed 3 is given twice"}};
  for (const auto& [seeds, message] : cases) {
    const auto r = testing::RunPitchlab("run " + cfg.string() + " --quiet --seeds '" +
                                            seeds + "' --out " + (dir / "s").string(),
                                        true);
    EXPECT_EQ(r.exit_code, 1) << seeds << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << seeds << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir / "s")) << seeds;
  }
  // --dry-run with --seeds checks every seed's config and plays nothing.
  const auto dry = testing::RunPitchlab(
      "run " + cfg.string() + " --seeds 4,9 --dry-run --out " + (dir / "d").string());
  ASSERT_EQ(dry.exit_code, 0) << dry.out;
  const auto j = nlohmann::json::parse(dry.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["seed"], 9);
  EXPECT_EQ(j[1]["resolved"]["seed"], 9);
  EXPECT_FALSE(fs::exists(dir / "d"));
}

TEST(TuneMessages, TooSmallBudgetAndOneValidationPairAreExplained) {
  const std::string out =
      (fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "TuneMessages").string();
  fs::remove_all(out);
  auto r = testing::RunPitchlab(
      "tune --tune k1 --against wall --budget-games 8 --minutes 0.1 --quiet --out " + out,
      true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  // cmaes on one parameter asks 4 candidates at once; 4 pairs x 2 games x 1 opponent
  // each, and the incumbent's and the leader's re-evaluations (8 games each).
  EXPECT_NE(r.out.find("budget_games: 8 games are fewer than the smallest meaningful "
                       "budget, 48: one generation of cmaes (4 candidates at once)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("48 = 1 generation x (4 candidates x 8 games + 2 re-evaluations "
                       "x 8 games)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Give at least 48"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("population size"), std::string::npos) << r.out;
  r = testing::RunPitchlab(
      "tune --tune k1 --against wall --budget-games 80 --validation-pairs 1 --out " + out,
      true);
  EXPECT_NE(r.exit_code, 0);
  // The config key's rule, named by the flag that gave it.
  EXPECT_NE(r.out.find("--validation-pairs: key 'tune.validation_pairs': must be 0 (no "
                       "validation) or 2 or more"),
            std::string::npos)
      << r.out;
  r = testing::RunPitchlab("tune --help");
  EXPECT_NE(r.out.find("0 = no validation, else 2 or more"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pitchlab
