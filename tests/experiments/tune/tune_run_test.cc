// The tuning driver on real (short) games: the objective's arithmetic, common random
// numbers and fresh seeds, resume, thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "base/text_file.h"
#include "experiments/run/game_run.h"
#include "experiments/stats/elo.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_objective.h"
#include "tests/experiments/tune/tune_test_def.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  return ReadTextFile(path, "test output");
}

std::vector<nlohmann::json> ReadLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

std::string TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("pitchlab_tune_" + name);
  fs::remove_all(p);
  return p.string();
}

// A small, fast run: two principle parameters against simurosot_default, 12 s games.
testing::TestTune SmallDef(const std::string& out) {
  testing::TestTune d;
  d.strategy = "principle";
  d.tune = {{"k1", {}, {}}, {"swap_margin", {}, {}}};
  d.opponents = {{"simurosot_default", 1.0}};
  d.objective = "goal_diff";
  d.algorithm = "cmaes";
  d.population = 4;
  d.pairs_per_candidate = 2;
  d.budget_games =
      60;  // 4 x 4 search + 2 x 4 re-evaluation = 24 per generation: 2 generations
  d.seed = 7;
  d.match.half_duration = 6.0;
  d.threads = 2;
  d.out_dir = out;
  d.progress = false;
  d.validation_pairs = 3;
  return d;
}

// RunTune, and its files written as the experiment runner writes them.
TuneResult RunAndWrite(const testing::TestTune& d) {
  TuneResult r = RunTune(d);
  for (const auto& [name, text] : r.files)
    WriteFileAtomically(d.out_dir + "/" + name, text);
  WriteFileAtomically(d.out_dir + "/summary.json", r.summary.dump(2) + "\n");
  return r;
}

const char* kFiles[] = {"trace.jsonl",     "trace.csv",    "best.toml",
                        "validation.json", "summary.json", "convergence.svg",
                        "games.jsonl"};

TEST(TuneObjectiveTest, EstimatesFromPairs) {
  // Two pairs against one opponent: (win, win, goal diff +2) and (win, loss, 0).
  const PairTable t = {{{1.0, 1.0, 2.0}, {1.0, 0.0, 0.0}}};
  const ObjectiveEstimate gd = EstimateObjective(TuneObjective::kGoalDiff, t, {1.0});
  EXPECT_DOUBLE_EQ(gd.value, 1.0);
  EXPECT_EQ(gd.pairs, 2);
  EXPECT_EQ(gd.games, 4);
  EXPECT_DOUBLE_EQ(gd.std_error, 1.0);  // sd sqrt(2) over sqrt(2)
  // t_{0.975, 1} = 12.706
  EXPECT_NEAR(gd.hi - gd.value, 12.7062, 1e-3);
  const ObjectiveEstimate sc = EstimateObjective(TuneObjective::kScore, t, {1.0});
  EXPECT_DOUBLE_EQ(sc.value, 0.75);
  // Elo: 3 points of 4 games plus one draw: 3.5 / 5 = 0.7.
  const ObjectiveEstimate elo = EstimateObjective(TuneObjective::kElo, t, {1.0});
  EXPECT_NEAR(elo.value, -400.0 * std::log10(1.0 / 0.7 - 1.0), 1e-9);
  EXPECT_TRUE(std::isfinite(
      EstimateObjective(TuneObjective::kElo, {{{1, 1, 3}, {1, 1, 1}}}, {1}).value));
  // Weights: opponent 0 counts three times as much as opponent 1.
  const PairTable two = {{{1, 1, 4}, {1, 1, 4}}, {{0, 0, -4}, {0, 0, 0}}};
  const ObjectiveEstimate w =
      EstimateObjective(TuneObjective::kGoalDiff, two, {3.0, 1.0});
  EXPECT_DOUBLE_EQ(w.value, 0.75 * 4 + 0.25 * -2);
  EXPECT_THROW(EstimateObjective(TuneObjective::kGoalDiff, two, {1.0}),
               std::invalid_argument);
  EXPECT_THROW(ParseTuneObjective("goals"), std::invalid_argument);
}

// PairSeed names the seeds a tuning run's gauntlet schedule plays, opponent by opponent.
TEST(TuneRunTest, PairSeedIsTheSeedOfTheGauntletsGames) {
  const Schedule s(MakeEntrants({"chaser", "wall", "idle"}), Gauntlet(3, 1), 3, 99,
                   std::make_shared<const MatchConfig>());
  for (std::int64_t i = 0; i < s.size(); ++i) {
    const Job j = s.At(i);
    EXPECT_EQ(j.seed, PairSeed(99, j.pair, j.encounter)) << i;
  }
  EXPECT_NE(PairSeed(99, 0, 1), PairSeed(99, 1, 0));
}

TEST(TuneRunTest, CommonSeedsInABatchFreshSeedsForReevaluationAndValidation) {
  const std::string out = TempDir("crn");
  const testing::TestTune d = SmallDef(out);
  const TuneResult r = RunAndWrite(d);
  ASSERT_EQ(r.summary["search"]["generations"].get<int>(), 2);
  // Every seed the run could use, by role.
  std::map<std::uint64_t, std::string> role;
  for (int g = 0; g < 2; ++g) {
    for (int p = 0; p < 2; ++p) {
      role[PairSeed(SearchSeedSet(d.seed, g), p, 0)] = "search" + std::to_string(g);
      role[PairSeed(ReevalSeedSet(d.seed, g), p, 0)] = "reeval" + std::to_string(g);
    }
  }
  for (int p = 0; p < 3; ++p) {
    role[PairSeed(ValidationSeedSet(d.seed, 0), p, 0)] = "validation";
    role[PairSeed(ValidationSeedSet(d.seed, 1), p, 0)] = "validation";
  }
  EXPECT_EQ(role.size(), 2u * 2 * 2 + 6) << "seed sets overlap";
  // Seeds each subject played, per role.
  std::map<std::string, std::map<std::string, std::multiset<std::uint64_t>>> seeds;
  const std::vector<nlohmann::json> games = ReadLines(out + "/games.jsonl");
  ASSERT_EQ(static_cast<std::int64_t>(games.size()),
            1 + r.summary["games_total"].get<std::int64_t>());
  for (std::size_t i = 1; i < games.size(); ++i) {
    const std::uint64_t seed = games[i]["seed"].get<std::uint64_t>();
    ASSERT_TRUE(role.count(seed)) << "game " << i << " has a seed of no known set";
    const std::string subject =
        games[i]["side"] == 0 ? games[i]["home"] : games[i]["away"];
    seeds[role[seed]][subject].insert(seed);
  }
  for (int g = 0; g < 2; ++g) {
    const auto& batch = seeds["search" + std::to_string(g)];
    EXPECT_EQ(batch.size(), 4u) << "generation " << g << " has 4 candidates";
    for (const auto& [subject, s] : batch) {
      EXPECT_EQ(s, batch.begin()->second) << subject << " did not play the batch's seeds";
      EXPECT_EQ(s.size(), 4u);  // 2 pairs x 2 games
    }
    EXPECT_GE(seeds["reeval" + std::to_string(g)].size(), 1u);
  }
  // Validation: best and start against the opponent, best against the defaults.
  EXPECT_EQ(seeds["validation"].size(), r.best_spec == r.start_spec ? 1u : 2u);
  // The trace has one line per evaluation and every kind.
  const std::vector<nlohmann::json> trace = ReadLines(out + "/trace.jsonl");
  std::map<std::string, int> kinds;
  for (const auto& t : trace) ++kinds[t["kind"].get<std::string>()];
  EXPECT_EQ(kinds["search"], 8);
  EXPECT_GE(kinds["reeval"], 2);
  EXPECT_EQ(kinds["validation"], 3);
  EXPECT_EQ(trace.size(), static_cast<std::size_t>(r.evaluations) + 3);  // + validation
  fs::remove_all(out);
}

TEST(TuneRunTest, ResumeFromACutStreamGivesIdenticalFiles) {
  const std::string a = TempDir("full"), b = TempDir("resumed");
  const TuneResult full = RunAndWrite(SmallDef(a));
  EXPECT_EQ(full.games_resumed, 0);
  // Keep the header and the first 30 games, plus half a line torn by a kill.
  fs::create_directories(b);
  {
    std::ifstream in(a + "/games.jsonl");
    std::ofstream cut(b + "/games.jsonl", std::ios::binary);
    std::string line;
    for (int i = 0; i < 31 && std::getline(in, line); ++i) cut << line << "\n";
    std::getline(in, line);
    cut << line.substr(0, line.size() / 2);
  }
  const TuneResult resumed = RunAndWrite(SmallDef(b));
  EXPECT_EQ(resumed.games_resumed, 30);
  EXPECT_EQ(resumed.games_played + 30, full.games_played);
  for (const char* f : kFiles) {
    EXPECT_EQ(ReadFile(a + "/" + f), ReadFile(b + "/" + f))
        << f << " differs after resume";
  }
  // A different definition refuses the stream and leaves it alone.
  testing::TestTune other = SmallDef(b);
  other.seed = 8;
  const std::string before = ReadFile(b + "/games.jsonl");
  EXPECT_THROW(RunAndWrite(other), std::runtime_error);
  EXPECT_EQ(ReadFile(b + "/games.jsonl"), before);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(TuneRunTest, ThreadCountChangesNothing) {
  const std::string a = TempDir("t1"), b = TempDir("t2");
  testing::TestTune d1 = SmallDef(a), d2 = SmallDef(b);
  d1.threads = 1;
  d2.threads = 2;
  d1.racing = d2.racing = true;  // racing decisions too
  d1.race_round_pairs = d2.race_round_pairs = 1;
  RunAndWrite(d1);
  RunAndWrite(d2);
  for (const char* f : kFiles)
    EXPECT_EQ(ReadFile(a + "/" + f), ReadFile(b + "/" + f)) << f;
  fs::remove_all(a);
  fs::remove_all(b);
}

// A generation's candidates go to the runner as one job list (GamePlayer::PlayEach):
// every game is numbered, seeded and recorded exactly as one Play per candidate, in
// turn, gave them, so a tuning run's outputs are unchanged.
TEST(TuneRunTest, OneJobListForManySubjectsIsTheStreamOfOnePlayEach) {
  const std::string a = TempDir("list"), b = TempDir("each");
  const auto match = std::make_shared<const MatchConfig>(SmallDef("").match);
  const std::vector<EntrantPtr> subjects =
      MakeEntrants({"principle(k1=0.2)", "principle(k1=0.6)", "chaser"});
  const std::vector<EntrantPtr> opponents = MakeEntrants({"simurosot_default", "wall"});
  const nlohmann::ordered_json header = {{"type", "pitchlab_test"}};
  auto same = [](const std::vector<PairTable>& x, const std::vector<PairTable>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t s = 0; s < x.size(); ++s) {
      for (std::size_t e = 0; e < x[s].size(); ++e) {
        for (std::size_t p = 0; p < x[s][e].size(); ++p) {
          const PairOutcome &u = x[s][e][p], &v = y[s][e][p];
          if (u.first_points != v.first_points || u.second_points != v.second_points ||
              u.goal_diff != v.goal_diff)
            return false;
        }
      }
    }
    return true;
  };
  std::vector<PairTable> list, each;
  std::vector<std::uint64_t> list_seeds, each_seeds;
  {
    GameRunOptions o;
    o.out_dir = a;
    o.threads = 2;
    GameRun run(header, o);
    GamePlayer player(&run, match);
    list = player.PlayEach(subjects, opponents, 11, 1, 2);
    list_seeds = player.seeds();
  }
  {
    GameRunOptions o;
    o.out_dir = b;
    o.threads = 2;
    GameRun run(header, o);
    GamePlayer player(&run, match);
    for (const EntrantPtr& s : subjects)
      each.push_back(player.Play(s, opponents, 11, 1, 2));
    each_seeds = player.seeds();
  }
  EXPECT_EQ(ReadFile(a + "/games.jsonl"), ReadFile(b + "/games.jsonl"));
  EXPECT_EQ(list_seeds, each_seeds);
  EXPECT_EQ(list_seeds.size(), 3u * 2 * 2 * 2);  // subjects x opponents x pairs x sides
  EXPECT_TRUE(same(list, each));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(TuneRunTest, BadDefinitionsFailBeforeAnyGame) {
  testing::TestTune d = SmallDef("");
  d.opponents.clear();
  EXPECT_THROW(RunAndWrite(d), std::invalid_argument);
  d = SmallDef("");
  d.budget_games = 10;  // less than one generation
  try {
    RunAndWrite(d);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("budget_games"), std::string::npos) << e.what();
  }
  d = SmallDef("");
  d.algorithm = "cmaez";
  EXPECT_THROW(RunAndWrite(d), std::invalid_argument);
  d = SmallDef("");
  d.opponents = {{"simurosot_defualt", 1.0}};
  EXPECT_THROW(RunAndWrite(d), std::invalid_argument);
}

// A definition refused for its algorithm, its options or its budget is refused before
// the stream's header is written: nothing in the folder blocks the corrected command.
TEST(TuneRunTest, RefusedDefinitionsWriteNoStream) {
  const std::string out = TempDir("refused");
  const auto refused = [&](testing::TestTune d, const char* field) {
    d.out_dir = out;
    try {
      RunAndWrite(d);
      ADD_FAILURE() << "expected an error naming " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out + "/games.jsonl")) << field << ": a stream was written";
  };
  testing::TestTune d = SmallDef(out);
  d.algorithm = "cmaez";
  refused(d, "algorithm");
  d = SmallDef(out);
  d.algorithm_options = {{"restarts", "sometimes"}};
  refused(d, "algorithm_options");
  d = SmallDef(out);
  d.algorithm_options = {{"popsize", "8"}};  // popsize_factor is the key
  refused(d, "algorithm_options");
  d = SmallDef(out);
  d.budget_games = 23;  // one generation: 4 x 4 + 2 x 4 = 24
  refused(d, "budget_games");
  d = SmallDef(out);
  d.algorithm = "nlopt_ln_bobyqa";
  d.algorithm_options = {{"local", "nlopt_ln_cobyla"}};  // MLSL's option only
  refused(d, "algorithm_options");
  // The corrected definition then runs in the same folder.
  EXPECT_NO_THROW(RunAndWrite(SmallDef(out)));
  EXPECT_TRUE(fs::exists(out + "/games.jsonl"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace pitchlab
