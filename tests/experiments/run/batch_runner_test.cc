// The batch runner and tournaments: schedules, byte-identical outputs whatever the
// thread count, resuming an interrupted run, refusing a stream of another run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "base/rng.h"
#include "base/text_file.h"
#include "experiments/run/job.h"
#include "experiments/tournament/tournament.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

std::string Slurp(const std::string& path) { return ReadTextFile(path, "test output"); }

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pitchlab_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

// A tournament and its run context.
struct SmallRun {
  TournamentDef def;
  RunContext run;
};

SmallRun SmallTournament(const std::string& out, int threads) {
  SmallRun t;
  t.def.entrants = {"chaser", "random(interval=20)", "wall"};
  t.run.pairs = 2;
  t.run.seed = 42;
  t.run.match.half_duration = 4.0;  // 2 x 4 s games keep the test fast
  t.run.threads = threads;
  t.run.out_dir = out;
  t.run.progress = false;
  return t;
}

TournamentResult RunTournament(const SmallRun& t) {
  return pitchlab::RunTournament(t.def, t.run);
}

std::shared_ptr<const MatchConfig> AnyMatch() {
  return std::make_shared<const MatchConfig>();
}

TEST(Schedule, PairsShareASeedAndSwapSides) {
  const std::vector<EntrantPtr> abc = MakeEntrants({"chaser", "idle", "wall"});
  const Schedule s(abc, RoundRobin(3), 2, 7, AnyMatch());
  ASSERT_EQ(s.size(), 2 * 2 * 3);
  for (std::int64_t i = 0; i < s.size(); i += 2) {
    const Job first = s.At(i), second = s.At(i + 1);
    EXPECT_EQ(first.seed, second.seed);
    EXPECT_EQ(first.home, second.away);
    EXPECT_EQ(first.away, second.home);
    EXPECT_EQ(first.side, 0);
    EXPECT_EQ(second.side, 1);
  }
  // Pair-major: the first round covers every encounter once.
  EXPECT_EQ(s.At(0).encounter, 0);
  EXPECT_EQ(s.At(2).encounter, 1);
  EXPECT_EQ(s.At(4).encounter, 2);
  EXPECT_EQ(s.At(6).pair, 1);
  EXPECT_NE(s.At(0).seed, s.At(2).seed);
  // A pure function of the definition.
  EXPECT_EQ(Schedule(abc, RoundRobin(3), 2, 7, AnyMatch()).At(9).seed, s.At(9).seed);
}

// The seed contract (job.h): a pair's seed depends on its two entrants' places and its
// pair number only, so an entrant added at the end keeps every earlier game.
TEST(Schedule, AnEntrantAddedAtTheEndKeepsEveryGameAndItsSeed) {
  const std::vector<EntrantPtr> three = MakeEntrants({"chaser", "idle", "wall"});
  std::vector<EntrantPtr> four = three;
  four.push_back(MakeEntrant("random"));
  const Schedule small(three, RoundRobin(3), 2, 7, AnyMatch());
  const Schedule large(four, RoundRobin(4), 3, 7, AnyMatch());
  std::map<std::tuple<std::string, std::string, std::uint64_t>, int> large_games;
  for (std::int64_t i = 0; i < large.size(); ++i) {
    const Job j = large.At(i);
    ++large_games[{j.home_spec(), j.away_spec(), j.seed}];
  }
  EXPECT_EQ(large_games.size(), static_cast<std::size_t>(large.size()));  // all distinct
  for (std::int64_t i = 0; i < small.size(); ++i) {
    const Job j = small.At(i);
    EXPECT_EQ(large_games.count({j.home_spec(), j.away_spec(), j.seed}), 1u) << i;
  }
  // The first encounter's pair index is its pair number: a series, a match and the
  // first encounter of any run share their seeds.
  EXPECT_EQ(PairIndex(0, 1, 5), 5u);
  EXPECT_EQ(PairIndex(1, 0, 5), 5u);
  EXPECT_EQ(PairIndex(0, 2, 0), std::uint64_t{1} << 32);
  EXPECT_EQ(PairIndex(1, 2, 3), (std::uint64_t{2} << 32) + 3);
  EXPECT_EQ(PairIndex(0, 3, 0), std::uint64_t{3} << 32);
  EXPECT_EQ(small.At(6).seed, SeedFor(7, PairIndex(0, 1, 1)));  // pair 1, encounter (0,1)
  EXPECT_EQ(small.At(8).seed, SeedFor(7, PairIndex(0, 2, 1)));  // pair 1, encounter (0,2)
  // Two encounters of the same two entrants would share seeds: refused.
  EXPECT_THROW(Schedule(three, {{0, 1, nullptr}, {1, 0, nullptr}}, 1, 7, AnyMatch()),
               std::invalid_argument);
  // A team against itself (the bench) has a number of its own.
  EXPECT_EQ(PairIndex(2, 2, 1), ((std::uint64_t{1} << 31) + 2) << 32 | 1);
}

TEST(Schedule, GauntletPlaysCandidatesAgainstThePool) {
  const auto g = Gauntlet(4, 1);
  ASSERT_EQ(g.size(), 3u);
  for (const auto& e : g) EXPECT_EQ(e.a, 0);
  EXPECT_THROW(Gauntlet(2, 2), std::invalid_argument);
}

TEST(Tournament, OutputsAreByteIdenticalAtOneAndTwoThreads) {
  const std::string d1 = FreshDir("t1"), d2 = FreshDir("t2");
  const TournamentResult r1 = RunTournament(SmallTournament(d1, 1));
  const TournamentResult r2 = RunTournament(SmallTournament(d2, 2));
  EXPECT_EQ(r1.games_played, 12);
  EXPECT_EQ(Slurp(d1 + "/games.jsonl"), Slurp(d2 + "/games.jsonl"));
  EXPECT_EQ(r1.summary.dump(), r2.summary.dump());
  EXPECT_EQ(CrosstableCsv(r1), CrosstableCsv(r2));
  EXPECT_EQ(r1.summary["encounters"].size(), 3u);
  EXPECT_EQ(r1.summary["ratings"].size(), 3u);
}

TEST(Tournament, AnInterruptedRunResumesToTheSameOutputs) {
  const std::string full = FreshDir("full"), cut = FreshDir("cut");
  const TournamentResult first = RunTournament(SmallTournament(full, 2));
  // Simulate kill -9 after 5 games, in the middle of writing the 6th line.
  std::filesystem::create_directories(cut);
  const std::string games = Slurp(full + "/games.jsonl");
  std::size_t pos = 0;
  for (int line = 0; line < 6; ++line) pos = games.find('\n', pos) + 1;  // header + 5
  {
    std::ofstream out(cut + "/games.jsonl", std::ios::binary);
    out << games.substr(0, pos) << games.substr(pos, 40);  // a torn 6th line
  }
  const TournamentResult resumed = RunTournament(SmallTournament(cut, 2));
  EXPECT_EQ(resumed.games_resumed, 5);
  EXPECT_EQ(resumed.games_played, 7);
  EXPECT_EQ(Slurp(full + "/games.jsonl"), Slurp(cut + "/games.jsonl"));
  EXPECT_EQ(first.summary.dump(), resumed.summary.dump());
  EXPECT_EQ(CrosstableCsv(first), CrosstableCsv(resumed));
  // Rerunning a finished run plays nothing and changes nothing.
  const TournamentResult again = RunTournament(SmallTournament(cut, 1));
  EXPECT_EQ(again.games_played, 0);
  EXPECT_EQ(first.summary.dump(), again.summary.dump());
  EXPECT_EQ(Slurp(full + "/games.jsonl"), Slurp(cut + "/games.jsonl"));
}

TEST(Tournament, AStreamOfADifferentRunIsRefusedAndLeftAlone) {
  const std::string dir = FreshDir("other");
  RunTournament(SmallTournament(dir, 2));
  const std::string before = Slurp(dir + "/games.jsonl");
  SmallRun other = SmallTournament(dir, 2);
  other.run.pairs =
      1;  // more pairs would extend the run (run_extend_test.cc); fewer never
  try {
    RunTournament(other);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("pairs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("games.jsonl"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Slurp(dir + "/games.jsonl"), before);
}

TEST(Tournament, BadEntrantsFailBeforeAnyGame) {
  SmallRun def = SmallTournament(FreshDir("bad"), 1);
  def.def.entrants = {"chaser", "chaserr"};
  EXPECT_THROW(RunTournament(def), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(def.run.out_dir + "/games.jsonl"));
  def.def.entrants = {"chaser"};
  EXPECT_THROW(RunTournament(def), std::invalid_argument);
}

TEST(TournamentCommand, JsonHasTheDocumentedShape) {
  const std::string dir = FreshDir("cli");
  const auto r = testing::RunPitchlab(
      "tournament --entrants 'chaser;idle' --pairs 2 --minutes 0.5 "
      "--json --quiet --out " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["encounters"].size(), 1u);
  const auto& e = j["encounters"][0];
  for (const char* k :
       {"a", "b", "games", "wins", "draws", "losses", "score", "score_ci95", "elo",
        "elo_ci95", "goal_diff", "goal_diff_ci95", "pentanomial"}) {
    EXPECT_TRUE(e.contains(k)) << k;
  }
  EXPECT_EQ(e["games"], 4);
  EXPECT_EQ(e["wins"].get<int>() + e["draws"].get<int>() + e["losses"].get<int>(), 4);
  EXPECT_GE(e["wins"].get<int>(), 3);  // chaser beats a team that never moves
  ASSERT_EQ(j["ratings"].size(), 2u);
  for (const auto& rt : j["ratings"]) {
    EXPECT_TRUE(rt.contains("spec") && rt.contains("elo") && rt.contains("elo_ci95"));
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/crosstable.csv"));
}

TEST(TestCommand, SprtAcceptsH1ForAClearlyStrongerCandidate) {
  const std::string dir = FreshDir("sprt");
  const auto r = testing::RunPitchlab(
      "test --candidate chaser --baseline idle --elo0 0 --elo1 50 "
      "--minutes 0.1 --max-pairs 100 --json --quiet --out " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sprt"]["result"], "H1");
  EXPECT_GE(j["sprt"]["llr"].get<double>(), j["sprt"]["upper_bound"].get<double>());
  EXPECT_LT(j["pairs"].get<int>(), 100);
}

}  // namespace
}  // namespace pitchlab
