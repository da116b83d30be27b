// The shortcut commands are `run` of a config made from flags (cli/kind_commands.cc) and
// the flags commands share are checked once (cli/shared_flags.h): every command refuses
// the same bad input the same way, naming the flag, before anything is written; the
// committed configs resolve to the hashes their results record; docs/config.md is the
// page the key tables make.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

using testing::RunPitchlab;

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(KindCommands, EmptyOrHollowEntrantListsAreClearErrorsNotCrashes) {
  const std::filesystem::path dir = testing::FreshTestDir("kind_commands");
  for (const char* list : {"''", "';'", "'chaser;;wall'", "' ; chaser'"}) {
    const auto r =
        RunPitchlab(std::string("tournament --entrants ") + list +
                        " --pairs 1 --minutes 0.1 --quiet --out " + (dir / "t").string(),
                    true);
    EXPECT_EQ(r.exit_code, 1) << list << "\n" << r.out;
    EXPECT_HAS(r.out, "pitchlab: error: --entrants");
    EXPECT_HAS(r.out, "empty item");
    EXPECT_FALSE(std::filesystem::exists(dir / "t" / "games.jsonl")) << list;
  }
  // One entrant is read, then refused by the key's own rule.
  const auto one = RunPitchlab(
      "tournament --entrants chaser --quiet --out " + (dir / "t").string(), true);
  EXPECT_EQ(one.exit_code, 1);
  EXPECT_HAS(one.out,
             "--entrants: key 'tournament.entrants': needs at least 2 entries, got 1");
}

TEST(KindCommands, AgainstWithAnEmptyItemIsRefused) {
  const std::filesystem::path dir = testing::FreshTestDir("kind_commands_against");
  const auto r = RunPitchlab(
      "tune --strategy chaser --tune keeper_line --against 'idle;;wall' --budget-games "
      "1000 --quiet --out " +
          (dir / "t").string(),
      true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_HAS(r.out, "--against: 'idle;;wall' has an empty item, item 2");
  EXPECT_FALSE(std::filesystem::exists(dir / "t" / "games.jsonl"));
}

// The console's tables show each entrant by its name= and never cut two entrants'
// specs into the same text.
TEST(KindCommands, ConsoleTablesShowNamesAndDistinctLabels) {
  const std::filesystem::path dir = testing::FreshTestDir("kind_commands_labels");
  const std::string a = "chaser(name=fast_one,max_speed=1.5)";
  const std::string b =
      "chaser(keeper_line=0.05,keeper_reach=0.17,position_gain=3,heading_gain=11)";
  const std::string c =
      "chaser(keeper_line=0.05,keeper_reach=0.17,position_gain=3,heading_gain=13)";
  const auto t =
      RunPitchlab("tournament --entrants '" + a + ";" + b + ";" + c +
                  "' --pairs 1 --minutes 0.02 --quiet --out " + (dir / "t").string());
  ASSERT_EQ(t.exit_code, 0) << t.out;
  const std::string standings = t.out.substr(t.out.find("Standings"));
  EXPECT_HAS(standings, ". fast_one ");
  EXPECT_EQ(standings.find(a), std::string::npos) << standings;
  // b and c differ only at the end: their standings lines' labels must differ.
  std::vector<std::string> labels;
  std::istringstream lines(standings);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(". chaser(") == 4)         // "   2. chaser(...": a standings row
      labels.push_back(line.substr(6, 40));  // the label, not the rank
  }
  ASSERT_EQ(labels.size(), 2u) << standings;
  EXPECT_NE(labels[0], labels[1]) << standings;
  const auto m = RunPitchlab("match --home '" + a + "' --away '" + b +
                             "' --games 2 --minutes 0.02 --quiet");
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const std::string header = m.out.substr(m.out.find("statistic (per game)"));
  EXPECT_HAS(header.substr(0, header.find('\n')), "fast_one");
}

// A named anchor is shown by its name where the standings say what they are anchored on
// (the console, summary.md's heading and the ratings plot said its spec).
TEST(KindCommands, TheAnchorIsShownByItsName) {
  const std::filesystem::path dir = testing::FreshTestDir("kind_commands_anchor");
  const auto t = RunPitchlab(
      "tournament --entrants 'wall;chaser(name=fast_one,max_speed=1.5)' --pairs 1 "
      "--minutes 0.02 --quiet --out " +
      (dir / "t").string());
  ASSERT_EQ(t.exit_code, 0) << t.out;
  EXPECT_HAS(t.out, "anchored on fast_one = 0");
  std::ifstream md(dir / "t" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_HAS(text, "anchored on `fast_one` = 0");
  EXPECT_EQ(text.find("anchored on `chaser("), std::string::npos) << text;
}

TEST(KindCommands, ANegativeOrHugeSeedIsRefusedByEveryCommand) {
  for (const std::string cmd :
       {"match --home chaser --away idle", "tournament --entrants 'chaser;idle'",
        "test --candidate chaser --baseline idle",
        "tune --tune keeper_line --strategy chaser --against idle --budget-games 40",
        "run experiments/quick_look.toml", "verify results/round_robin",
        "check --strategy chaser"}) {
    for (const char* seed : {"-1", "9223372036854775808", "1x", ""}) {
      const auto r =
          RunPitchlab(cmd + " --seed '" + seed + "'", true, PITCHLAB_SOURCE_DIR);
      EXPECT_NE(r.exit_code, 0) << cmd << " --seed " << seed;
      EXPECT_HAS(r.out, "--seed");
    }
  }
}

TEST(KindCommands, MinutesMustBeAFiniteNumberInRangeEverywhere) {
  for (const std::string cmd :
       {"match --home chaser --away idle", "tournament --entrants 'chaser;idle'",
        "test --candidate chaser --baseline idle", "run experiments/quick_look.toml",
        "check --strategy chaser", "bench"}) {
    for (const char* minutes : {"nan", "inf", "0", "121", "-1", "1e"}) {
      const auto r =
          RunPitchlab(cmd + " --minutes " + minutes, true, PITCHLAB_SOURCE_DIR);
      EXPECT_NE(r.exit_code, 0) << cmd << " --minutes " << minutes;
      EXPECT_HAS(r.out, "--minutes");
    }
  }
}

TEST(KindCommands, AKeysRuleIsTheFlagsRuleAndTheErrorNamesBoth) {
  const auto r = RunPitchlab(
      "test --candidate chaser --baseline idle --alpha 0.7 --quiet --out /nonexistent/x",
      true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r.out,
             "--alpha: key 'sprt.alpha': must be a number in [1e-06, 0.5], got 0.7");
  const auto set = RunPitchlab(
      "test --candidate chaser --baseline idle --set sprt.alpha=0.7 --quiet --out /x",
      true);
  EXPECT_HAS(set.out,
             "--set sprt.alpha: key 'sprt.alpha': must be a number in [1e-06, 0.5]");
}

// The committed configs resolve to the hash of the config their result was made from:
// the reader is the same reader (summary.json holds the hash).
TEST(KindCommands, CommittedConfigsKeepTheirHashes) {
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(PITCHLAB_SOURCE_DIR) / "results")) {
    const std::filesystem::path summary = e.path() / "summary.json";
    const std::filesystem::path config = std::filesystem::path(PITCHLAB_SOURCE_DIR) /
                                         "experiments" /
                                         (e.path().filename().string() + ".toml");
    if (!std::filesystem::exists(summary) || !std::filesystem::exists(config)) continue;
    const auto want = nlohmann::json::parse(Slurp(summary))["config_hash"];
    const auto r =
        RunPitchlab("run experiments/" + config.filename().string() + " --dry-run", false,
                    PITCHLAB_SOURCE_DIR);
    ASSERT_EQ(r.exit_code, 0) << config;
    EXPECT_EQ(nlohmann::json::parse(r.out)["config_hash"], want) << config;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(KindCommands, TheKeysReferenceIsTheCommittedPage) {
  const auto r = RunPitchlab("run --keys --markdown");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out,
            Slurp(std::filesystem::path(PITCHLAB_SOURCE_DIR) / "docs" / "config.md"))
      << "docs/config.md is stale: regenerate it with `pitchlab run --keys --markdown > "
         "docs/config.md`";
  const auto one = RunPitchlab("run --keys sweep");
  EXPECT_HAS(one.out, "[sweep]");
  EXPECT_HAS(one.out, "design");
  const auto bad = RunPitchlab("run --keys sweeep", true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_HAS(bad.out, "unknown kind 'sweeep'");
}

}  // namespace
}  // namespace pitchlab
