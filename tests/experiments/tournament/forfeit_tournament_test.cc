// Bad SimuroSot libraries in tournaments (the real command line, 3 entrants, 2
// threads): the bad entrant's games are forfeits with their reasons, every other game
// is the game a run without it plays, the run exits 0 and its summary lists the
// forfeits; a resume after losing the last games plays them again identically. A
// library with global state gives the same tournament at 1 and 2 threads, in both
// isolation modes, each game the game played alone. A resume with a changed library
// file is refused, naming it. The test teams: tests/strategies/foreign/libs/test_team.c.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/text_file.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"
#include "tests/cli_runner.h"
#include "tests/strategies/foreign/test_team_libs.h"

namespace pitchlab {
namespace {

using testing::Spec;
using testing::TeamLib;

// Per process: ctest runs each test in a process of its own, two at a time.
std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pitchlab_forfeits_" +
                          std::to_string(getpid()) + "_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<nlohmann::ordered_json> GameLines(const std::string& dir) {
  std::ifstream in(dir + "/games.jsonl");
  std::string line;
  std::vector<nlohmann::ordered_json> out;
  std::getline(in, line);  // header
  while (std::getline(in, line)) out.push_back(nlohmann::ordered_json::parse(line));
  return out;
}

testing::CliResult Tournament(const std::vector<std::string>& entrants,
                              const std::string& dir, int threads = 2) {
  std::string list;
  for (const std::string& e : entrants) list += (list.empty() ? "" : ";") + e;
  return testing::RunPitchlab("tournament --entrants '" + list +
                                  "' --pairs 1 --minutes 0.1 --seed 7 --threads " +
                                  std::to_string(threads) + " --out " + dir,
                              true);
}

// Cuts the last `n` game lines off DIR/games.jsonl.
void DropLastGames(const std::string& dir, int n) {
  const std::string path = dir + "/games.jsonl";
  std::string text = ReadTextFile(path, "stream");
  for (int k = 0; k <= n; ++k) text.resize(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

struct BadCase {
  const char* team;
  const char* args;
  const char* reason;
};
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.team; }

class BadEntrantTest : public ::testing::TestWithParam<BadCase> {
 protected:
  // The run without the bad entrant: a well-behaved library in its place.
  static void SetUpTestSuite() {
    baseline_dir_ = new std::string(FreshDir("baseline"));
    const testing::CliResult r =
        Tournament({"chaser", "idle", Spec(TeamLib("plain"))}, *baseline_dir_);
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*baseline_dir_);
    delete baseline_dir_;
  }
  static std::string* baseline_dir_;
};
std::string* BadEntrantTest::baseline_dir_ = nullptr;

TEST_P(BadEntrantTest, ItsGamesAreForfeitsAndNoOtherGameChanges) {
  const BadCase& c = GetParam();
  const std::string dir = FreshDir(c.team);
  const std::string bad = Spec(TeamLib(c.team), c.args);
  const testing::CliResult r = Tournament({"chaser", "idle", bad}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto games = GameLines(dir);
  const auto baseline = GameLines(*baseline_dir_);
  ASSERT_EQ(games.size(), 6u);
  ASSERT_EQ(baseline.size(), 6u);
  int forfeits = 0;
  for (std::size_t g = 0; g < games.size(); ++g) {
    const auto& line = games[g];
    const bool bad_home = line["home"] == bad, bad_away = line["away"] == bad;
    if (!bad_home && !bad_away) {
      EXPECT_EQ(line, baseline[g]) << "game " << g << " differs from the run without it";
      continue;
    }
    ASSERT_TRUE(line.contains("forfeit")) << line.dump();
    ++forfeits;
    EXPECT_EQ(line["forfeit"]["team"], bad_home ? "home" : "away");
    const std::string reason = line["forfeit"]["reason"];
    EXPECT_NE(reason.find(c.reason), std::string::npos) << reason;
  }
  EXPECT_EQ(forfeits, 4);
  // The summary lists them, and the console too.
  const auto summary =
      nlohmann::ordered_json::parse(ReadTextFile(dir + "/summary.json", "s"));
  const auto& listed = summary["tournament"]["forfeits"];
  ASSERT_EQ(listed.size(), 1u) << summary.dump(1);
  EXPECT_EQ(listed[0]["entrant"], bad);
  EXPECT_EQ(listed[0]["forfeits"], 4);
  EXPECT_NE(r.out.find("Forfeits ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(c.reason), std::string::npos) << r.out;

  // A resume after losing the last two games: the same stream, the same summary.
  const std::string stream = ReadTextFile(dir + "/games.jsonl", "stream");
  DropLastGames(dir, 2);
  const testing::CliResult again = Tournament({"chaser", "idle", bad}, dir);
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(ReadTextFile(dir + "/games.jsonl", "stream"), stream);
  EXPECT_EQ(nlohmann::ordered_json::parse(
                ReadTextFile(dir + "/summary.json", "s"))["tournament"],
            summary["tournament"]);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Libraries, BadEntrantTest,
    ::testing::Values(
        BadCase{"segfault", "", "Strategy: killed by signal SIGSEGV"},
        BadCase{"abort", "", "Strategy: killed by signal SIGABRT"},
        BadCase{"exit", "", "(exit code 3)"},
        BadCase{"stack", "", "Strategy: killed by signal SIGSEGV"},
        BadCase{"throw", "", "threw an exception of type 'int'"},
        BadCase{"loop", ",call_timeout=0.2", "Strategy: no answer within 0.2 s"},
        BadCase{"slow", ",call_timeout=0.25", "Strategy: no answer within 0.25 s"},
        BadCase{"nan", "", "not a finite number"},
        BadCase{"no_strategy", "", "has no symbol 'Strategy'"},
        BadCase{"not_a_library", "", "cannot load the library"}),
    [](const auto& info) { return std::string(info.param.team); });

// Global state: the same file on both sides of a game (two specs, one file), at 1 and
// 2 threads, in both isolation modes: one tournament, each game as played alone.
class GlobalTournamentTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GlobalTournamentTest, TheSameGamesAtOneAndTwoThreadsAndAlone) {
  const std::string args = std::string(",isolate=") + GetParam();
  const std::vector<std::string> entrants{
      Spec(TeamLib("global"), args), Spec(TeamLib("global"), args + ",colour=yellow"),
      "chaser"};
  const std::string one = FreshDir(std::string("global1_") + GetParam());
  const std::string two = FreshDir(std::string("global2_") + GetParam());
  ASSERT_EQ(Tournament(entrants, one, 1).exit_code, 0);
  ASSERT_EQ(Tournament(entrants, two, 2).exit_code, 0);
  EXPECT_EQ(ReadTextFile(one + "/games.jsonl", "a"),
            ReadTextFile(two + "/games.jsonl", "b"));
  EXPECT_EQ(ReadTextFile(one + "/crosstable.csv", "a"),
            ReadTextFile(two + "/crosstable.csv", "b"));
  MatchConfig config;
  config.half_duration = 3.0;  // --minutes 0.1
  const Schedule schedule(MakeEntrants(entrants), RoundRobin(3), 1, 7,
                          std::make_shared<const MatchConfig>(config));
  const auto games = GameLines(two);
  ASSERT_EQ(games.size(), 6u);
  for (std::size_t g = 0; g < games.size(); ++g) {
    EXPECT_FALSE(games[g].contains("forfeit")) << games[g].dump();
    const MatchResult alone = PlayGame(schedule.At(static_cast<std::int64_t>(g))).result;
    EXPECT_EQ(games[g]["hash"], fmt::format("{:016x}", alone.hash)) << "game " << g;
  }
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
}

INSTANTIATE_TEST_SUITE_P(Isolation, GlobalTournamentTest,
                         ::testing::Values("process", "none"));

TEST(LibraryHashTest, AResumeWithAChangedLibraryIsRefusedNamingIt) {
  const std::string dir = FreshDir("changed");
  std::filesystem::create_directories(dir);
  const std::string lib = dir + "/team.so";
  std::filesystem::copy_file(TeamLib("plain"), lib);
  ASSERT_EQ(Tournament({"chaser", Spec(lib)}, dir + "/out").exit_code, 0);
  const std::string stream = ReadTextFile(dir + "/out/games.jsonl", "stream");
  DropLastGames(dir + "/out", 1);
  std::filesystem::copy_file(TeamLib("global"), lib,
                             std::filesystem::copy_options::overwrite_existing);
  const testing::CliResult r = Tournament({"chaser", Spec(lib)}, dir + "/out");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("the library file '" + lib + "' has changed"), std::string::npos)
      << r.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pitchlab
