// The tuning run's hall of fame (experiments/tune/tune.h) on real, short games: the
// champions' admission and cap, their stable seed indices, thread independence, resume,
// a changed definition refused, and hall_of_fame = 0 leaving every byte as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "base/text_file.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/run/game_run.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_objective.h"
#include "experiments/tune/tune_recommend.h"
#include "optimizer/optimizer.h"
#include "tests/experiments/tune/tune_test_def.h"
#include "tests/test_dir.h"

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

// A fresh folder for one run, under the build tree (not a shared /tmp: two suites on
// one machine must not meet), per test and name.
std::string TempDir(const std::string& name) {
  const fs::path p = fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "tune_hall_of_fame" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() /
                     name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p.string();
}

// A cheap run: chaser's two keeper parameters against idle and random, 12 s games, one
// pair per candidate and opponent, a few generations; hall of fame of `n`.
testing::TestTune HofDef(const std::string& out, std::int64_t n) {
  testing::TestTune d;
  d.strategy = "chaser";
  d.tune = {{"keeper_line", {}, {}}, {"keeper_reach", {}, {}}};
  d.opponents = {{"idle", 1.0}, {"random", 1.0}};
  d.objective = "goal_diff";
  d.algorithm = "cmaes";
  d.population = 3;
  d.step = 0.5;
  d.pairs_per_candidate = 1;
  // 20 games a generation without champions, 30 with one, 40 with two.
  d.budget_games = 200;
  d.seed = 11;
  d.match.half_duration = 6.0;
  d.threads = 2;
  d.out_dir = out;
  d.progress = false;
  d.validation_pairs = 2;
  d.hall_of_fame = n;
  d.hall_of_fame_weight = 2.0;
  return d;
}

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

void ExpectSameFiles(const std::string& a, const std::string& b,
                     const std::string& what) {
  for (const char* f : kFiles)
    EXPECT_EQ(ReadFile(a + "/" + f), ReadFile(b + "/" + f)) << f << " differs: " << what;
}

// The hall as the trace tells it: champion spec -> opponent index, and per generation
// the champions playing it.
struct Hall {
  std::map<std::string, int> index;
  std::map<std::int64_t, std::set<std::string>> playing;  // generation -> specs
  int admitted = 0, dropped = 0;
};
Hall HallOfTrace(const std::string& out) {
  Hall h;
  std::set<std::string> kept;
  std::int64_t last_generation = -1;
  for (const auto& t : ReadLines(out + "/trace.jsonl")) {
    const std::string kind = t["kind"];
    const std::int64_t g = t["generation"];
    if (kind == "admit") {
      ++h.admitted;
      kept.insert(t["against"].get<std::string>());
      h.index[t["against"]] = t["opponent_index"].get<int>();
    } else if (kind == "drop") {
      ++h.dropped;
      kept.erase(t["against"].get<std::string>());
    } else if (kind == "search" || kind == "reeval") {
      EXPECT_TRUE(t.contains("pool_value")) << t;
      if (g != last_generation) h.playing[g] = kept;
      last_generation = g;
    }
  }
  return h;
}

// Admitted champions play every later generation's search with the seeds of their
// stable opponent index; no more than N play at once; every file says so.
TEST(TuneHallOfFameTest, ChampionsJoinWithStableSeedIndicesAndTheCapHolds) {
  const std::string out = TempDir("cap");
  const testing::TestTune d = HofDef(out, 1);
  const TuneResult r = RunAndWrite(d);
  const Hall h = HallOfTrace(out);
  ASSERT_GE(h.admitted, 2) << "this run is meant to admit (and so drop) champions";
  EXPECT_EQ(h.dropped, h.admitted - 1) << "N = 1: each new champion replaces the last";
  // Indices: M = 2 fixed opponents, then 2, 3, ... in admission order, never reused.
  std::set<int> indices;
  for (const auto& [spec, i] : h.index) indices.insert(i);
  EXPECT_EQ(static_cast<int>(indices.size()), h.admitted);
  EXPECT_EQ(*indices.begin(), 2);
  EXPECT_EQ(*indices.rbegin(), 2 + h.admitted - 1);
  for (const auto& [g, specs] : h.playing)
    EXPECT_LE(specs.size(), 1u) << "generation " << g;

  // Every seed the run may use: (phase, generation, opponent index) of each. Every game
  // must have one, with its opponent's index: idle 0, random 1, champion j 2 + j.
  struct Role {
    std::string phase;
    std::int64_t generation;
    int index;
  };
  std::map<std::uint64_t, Role> role;
  const int indices_seen = 2 + h.admitted;
  for (std::int64_t g = 0; g < 64; ++g) {
    for (int i = 0; i < indices_seen; ++i) {
      role[PairSeed(SearchSeedSet(d.seed, g), 0, i)] = {"search", g, i};
      role[PairSeed(ReevalSeedSet(d.seed, g), 0, i)] = {"reeval", g, i};
    }
  }
  for (int p = 0; p < 2; ++p) {
    for (int i = 0; i < indices_seen; ++i)
      role[PairSeed(ValidationSeedSet(d.seed, 0), p, i)] = {"validation", -1, i};
    role[PairSeed(ValidationSeedSet(d.seed, 1), p, 0)] = {"head_to_head", -1, 0};
  }
  const auto index_of = [&](const std::string& opponent) {
    if (opponent == "idle") return 0;
    if (opponent == "random") return 1;
    return h.index.count(opponent) ? h.index.at(opponent) : -1;
  };
  std::map<std::int64_t, std::set<std::string>> met;  // g -> opponents met in search
  const std::vector<nlohmann::json> games = ReadLines(out + "/games.jsonl");
  ASSERT_FALSE(games[0].contains("side")) << "line 0 is the header";
  EXPECT_EQ(games[0]["run"]["hall_of_fame"]["size"], 1) << games[0].dump();
  EXPECT_EQ(games[0]["run"]["hall_of_fame"]["weight"], 2.0);
  std::map<std::string, std::int64_t> checked;  // champion -> search games
  for (std::size_t i = 1; i < games.size(); ++i) {
    const auto& game = games[i];
    const std::string opponent = game["side"] == 0 ? game["away"] : game["home"];
    const auto found = role.find(game["seed"].get<std::uint64_t>());
    ASSERT_NE(found, role.end()) << "game " << i << " has a seed of no known set";
    const Role& rl = found->second;
    if (rl.phase == "head_to_head") {
      EXPECT_EQ(opponent, "chaser") << "game " << i;
      continue;
    }
    EXPECT_EQ(rl.index, index_of(opponent)) << "game " << i << " against " << opponent
                                            << " has the seed of index " << rl.index;
    if (rl.phase == "search") {
      met[rl.generation].insert(opponent);
      if (h.index.count(opponent)) ++checked[opponent];
    }
  }
  for (const auto& [spec, i] : h.index) {
    EXPECT_GT(checked[spec], 0)
        << spec << " (index " << i << ") never played a search game";
  }
  // Each generation's search met the fixed opponents and exactly its champions.
  for (const auto& [g, specs] : h.playing) {
    std::set<std::string> expected = {"idle", "random"};
    expected.insert(specs.begin(), specs.end());
    EXPECT_EQ(met[g], expected) << "generation " << g;
  }
  // A champion plays only from its admission on: no game against it before.
  for (const auto& [g, specs] : met) {
    for (const std::string& s : specs) {
      if (!h.index.count(s)) continue;
      EXPECT_TRUE(h.playing.count(g) && h.playing.at(g).count(s))
          << s << " played generation " << g;
    }
  }
  // summary.json lists every champion; validation plays the fixed opponents and the one
  // kept, marked.
  const auto& hall = r.summary["hall_of_fame"];
  ASSERT_EQ(static_cast<int>(hall["champions"].size()), h.admitted);
  int kept = 0;
  for (const auto& c : hall["champions"]) {
    kept += c["kept"].get<bool>() ? 1 : 0;
    EXPECT_EQ(c["opponent_index"].get<int>(), h.index.at(c["spec"].get<std::string>()));
    EXPECT_TRUE(c["params"].contains("keeper_line")) << c.dump();
  }
  EXPECT_EQ(kept, 1);
  const auto validation = nlohmann::json::parse(ReadFile(out + "/validation.json"));
  ASSERT_EQ(validation["against"].size(), 3u) << validation.dump(1);
  EXPECT_EQ(validation["against"][0]["champion"], false);
  EXPECT_EQ(validation["against"][1]["champion"], false);
  EXPECT_EQ(validation["against"][2]["champion"], true);
  EXPECT_EQ(validation["against"][2]["opponent_index"], 2 + h.admitted - 1);
  EXPECT_EQ(validation["against"][2]["weight"], 2.0);
  EXPECT_TRUE(validation["head_to_head"]["sprt"].contains("status"));
  // Validation seeds against the champion are those of its index.
  std::set<std::uint64_t> validation_seeds;
  const std::string last = validation["against"][2]["opponent"];
  for (std::size_t i = 1; i < games.size(); ++i) {
    const std::string opponent =
        games[i]["side"] == 0 ? games[i]["away"] : games[i]["home"];
    if (opponent == last) validation_seeds.insert(games[i]["seed"].get<std::uint64_t>());
  }
  EXPECT_TRUE(validation_seeds.count(
      PairSeed(ValidationSeedSet(d.seed, 0), 1, 2 + h.admitted - 1)));
  // The CSV has the hall's columns.
  const std::string csv = ReadFile(out + "/trace.csv");
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",pool_value,opponent_index"),
            std::string::npos);
  EXPECT_NE(csv.find(",admit,"), std::string::npos);
  EXPECT_NE(csv.find(",drop,"), std::string::npos);
  fs::remove_all(out);
}

TEST(TuneHallOfFameTest, OneAndTwoThreadsAndAResumeGiveTheSameFiles) {
  const std::string a = TempDir("t1"), b = TempDir("t2"), c = TempDir("resumed");
  testing::TestTune d1 = HofDef(a, 2), d2 = HofDef(b, 2);
  d1.threads = 1;
  d2.threads = 2;
  const TuneResult full = RunAndWrite(d1);
  RunAndWrite(d2);
  ASSERT_GE(HallOfTrace(a).admitted, 1);
  ExpectSameFiles(a, b, "1 vs 2 threads");
  // Killed midway: the header and the first K games, and half a line torn off; K after
  // the first champion was admitted (its games are in the stream).
  const std::vector<nlohmann::json> games = ReadLines(a + "/games.jsonl");
  const std::int64_t k = static_cast<std::int64_t>(games.size()) * 3 / 5;
  ASSERT_GT(k, 50);  // past generations 0 and 1 (20 + 30 games)
  fs::create_directories(c);
  {
    std::ifstream in(a + "/games.jsonl");
    std::ofstream cut(c + "/games.jsonl", std::ios::binary);
    std::string line;
    for (std::int64_t i = 0; i < 1 + k && std::getline(in, line); ++i)
      cut << line << "\n";
    std::getline(in, line);
    cut << line.substr(0, line.size() / 2);
  }
  const TuneResult resumed = RunAndWrite(HofDef(c, 2));
  EXPECT_EQ(resumed.games_resumed, k);
  EXPECT_EQ(resumed.games_played + k, full.games_played);
  ExpectSameFiles(a, c, "after resume");
  // Another hall (size or weight) is another run: the stream is refused, untouched.
  const std::string before = ReadFile(c + "/games.jsonl");
  testing::TestTune other = HofDef(c, 3);
  EXPECT_THROW(RunAndWrite(other), std::runtime_error);
  other = HofDef(c, 2);
  other.hall_of_fame_weight = 1.0;
  EXPECT_THROW(RunAndWrite(other), std::runtime_error);
  other = HofDef(c, 0);
  EXPECT_THROW(RunAndWrite(other), std::runtime_error);
  EXPECT_EQ(ReadFile(c + "/games.jsonl"), before);
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(c);
}

// hall_of_fame = 0 in a config is the run without the key, file for file; the header
// has no hall_of_fame then.
TEST(TuneHallOfFameTest, ZeroIsTheRunWithoutTheKey) {
  const std::string config =
      "kind = \"tune\"\nseed = 3\npairs = 1\nminutes = 0.2\n[tune]\nstrategy = "
      "\"chaser\"\nparams = [\"keeper_line\", \"keeper_reach\"]\nopponents = [\"idle\", "
      "\"random\"]\npopulation = 3\nbudget_games = 60\nvalidation_pairs = 2\n";
  const ExperimentConfig absent = ParseExperimentConfig(config, "absent.toml");
  const ExperimentConfig zero = ParseExperimentConfig(
      config + "hall_of_fame = 0\nhall_of_fame_weight = 3.0\n", "zero.toml");
  EXPECT_EQ(zero.Section<TuneDef>().hall_of_fame, 0);
  EXPECT_EQ(TuneRunJson(testing::FromConfig(absent)).dump(),
            TuneRunJson(testing::FromConfig(zero)).dump());
  EXPECT_FALSE(TuneRunJson(testing::FromConfig(absent)).contains("hall_of_fame"));
  const std::string a = TempDir("absent"), b = TempDir("zero");
  testing::TestTune da = testing::FromConfig(absent), db = testing::FromConfig(zero);
  for (testing::TestTune* d : {&da, &db}) {
    d->threads = 2;
    d->progress = false;
  }
  da.out_dir = a;
  db.out_dir = b;
  RunAndWrite(da);
  RunAndWrite(db);
  ExpectSameFiles(a, b, "hall_of_fame = 0 vs absent");
  EXPECT_EQ(ReadFile(a + "/trace.csv").find("pool_value"), std::string::npos);
  EXPECT_EQ(ReadFile(a + "/validation.json").find("champion"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

// The game player's opponent indices: pair p against an opponent of index i has the
// seed PairSeed(S, p, i), the gauntlet's encounter (0, i + 1), whoever else plays.
TEST(TuneHallOfFameTest, OpponentIndicesGiveTheSeedsOfTheirEncounter) {
  const auto match = std::make_shared<const MatchConfig>(HofDef("", 1).match);
  const nlohmann::ordered_json header = {{"type", "pitchlab_test"}};
  GameRunOptions o;
  o.threads = 2;
  GameRun run(header, o);
  GamePlayer player(&run, match);
  const std::vector<EntrantPtr> opponents = MakeEntrants({"idle", "random", "wall"});
  player.PlayEach(MakeEntrants({"chaser"}), opponents, 42, 0, 2, {0, 1, 5});
  const std::vector<int> index = {0, 1, 5};
  std::vector<std::uint64_t> expected;
  for (int p = 0; p < 2; ++p) {
    for (int e = 0; e < 3; ++e) {
      expected.push_back(PairSeed(42, p, index[e]));
      expected.push_back(PairSeed(42, p, index[e]));
    }
  }
  EXPECT_EQ(player.seeds(), expected);
  EXPECT_THROW(player.PlayEach(MakeEntrants({"chaser"}), opponents, 42, 0, 1, {0, 2, 2}),
               std::invalid_argument);
  EXPECT_THROW(player.PlayEach(MakeEntrants({"chaser"}), opponents, 42, 0, 1, {0, 1}),
               std::invalid_argument);
}

// Config errors name the file, line and column and the key, as every [tune] key does.
// The reported best is chosen on the fixed opponents alone (tune.h (b)): its value in
// summary.json is the pooled pool_value of its trace lines, and it is the point the
// rule picks from those values (lowest pooled mean among points evaluated twice or
// more, else once), not from the values with the champions' games.
TEST(TuneHallOfFameTest, TheBestIsChosenOnTheFixedOpponents) {
  const std::string out = testing::FreshTestDir("tune_hall_of_fame").string();
  const TuneResult r = RunAndWrite(HofDef(out, 2));
  ASSERT_GE(HallOfTrace(out).admitted, 1) << "this run is meant to admit champions";
  struct Point {
    double sum = 0.0;
    int n = 0;
  };
  std::map<std::string, Point> points;  // params -> pool values (one pair per opponent)
  for (const auto& t : ReadLines(out + "/trace.jsonl")) {
    const std::string kind = t["kind"];
    if ((kind != "search" && kind != "reeval") || t["subject"] != "candidate") continue;
    Point& p = points[t["params"].dump()];
    p.sum += t["pool_value"].get<double>();
    ++p.n;
  }
  std::string best;
  double best_value = 0.0;
  for (int min_n : {2, 1}) {
    for (const auto& [params, p] : points) {
      if (p.n < min_n) continue;
      const double v = p.sum / p.n;
      if (best.empty() || v > best_value) {
        best = params;
        best_value = v;
      }
    }
    if (!best.empty()) break;
  }
  ASSERT_FALSE(best.empty());
  const auto summary = nlohmann::json::parse(ReadFile(out + "/summary.json"));
  EXPECT_NEAR(summary["best"]["value"].get<double>(), best_value, 1e-9);
  EXPECT_NEAR(r.best_value, best_value, 1e-9);
  EXPECT_EQ(summary["best"]["params"].dump(), best) << "the best by the fixed opponents";
}

// The rule itself, where no point is evaluated twice: the fixed opponents' archive
// decides, never the optimizer's values (which include the champions' games); without
// a hall of fame, or before any evaluation, the optimizer's Recommendation().
TEST(TuneHallOfFameTest, TheRecommendationFallsBackOnTheFixedOpponents) {
  OptimizerOptions o;
  o.dimension = 1;
  o.budget = 3;
  o.population = 3;
  o.seed = 5;
  const std::unique_ptr<Optimizer> opt = MakeOptimizer("random", o);
  const std::vector<Candidate> batch = opt->Ask();
  ASSERT_EQ(batch.size(), 3u);
  // Minimized values: the optimizer's best is candidate 0, the fixed opponents' is 2.
  opt->Tell(batch, {{-5.0, 0.1, 2}, {0.0, 0.1, 2}, {1.0, 0.1, 2}});
  EvaluationArchive fixed;
  EXPECT_EQ(TuneRecommendation(&fixed, *opt), opt->Recommendation())
      << "nothing evaluated";
  const double fixed_values[] = {3.0, 2.0, -1.0};
  for (std::size_t c = 0; c < batch.size(); ++c)
    fixed.Add(fixed.Register(batch[c].x), {fixed_values[c], 0.1, 2});
  EXPECT_EQ(opt->Recommendation(), batch[0].x);
  EXPECT_EQ(TuneRecommendation(nullptr, *opt), batch[0].x);
  EXPECT_EQ(TuneRecommendation(&fixed, *opt), batch[2].x) << "once each: the fixed best";
  // A point evaluated twice comes first (the optimizer's rule, on the fixed values).
  fixed.Add(1, {2.0, 0.1, 2});
  EXPECT_EQ(TuneRecommendation(&fixed, *opt), batch[1].x);
}

TEST(TuneHallOfFameTest, ConfigErrorsNameThePlaceAndTheKey) {
  const std::string head =
      "kind = \"tune\"\n[tune]\nparams = [\"keeper_line\"]\nstrategy = \"chaser\"\n"
      "opponents = [\"idle\"]\n";
  const auto error = [&](const std::string& extra) {
    try {
      ParseExperimentConfig(head + extra, "exp.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error("hall_of_fame = -1\n");
  EXPECT_NE(e.find("exp.toml:6:16:"), std::string::npos) << e;
  EXPECT_NE(e.find("'tune.hall_of_fame'"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1000]"), std::string::npos) << e;
  e = error("hall_of_fame = 2\nhall_of_fame_weight = 0.0\n");
  EXPECT_NE(e.find("exp.toml:7:23:"), std::string::npos) << e;
  EXPECT_NE(e.find("'tune.hall_of_fame_weight'"), std::string::npos) << e;
  EXPECT_NE(e.find("must be in (0, 1e+06]"), std::string::npos) << e;
  e = error("hall_of_fame_weight = -2\n");
  EXPECT_NE(e.find("exp.toml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("'tune.hall_of_fame_weight'"), std::string::npos) << e;
  e = error("hall_of_fame = \"two\"\n");
  EXPECT_NE(e.find("'tune.hall_of_fame'"), std::string::npos) << e;
  e = error("hall_of_fam = 2\n");
  EXPECT_NE(e.find("did you mean 'hall_of_fame'"), std::string::npos) << e;
  // RunTune checks a definition made in code the same way.
  testing::TestTune d = HofDef("", -1);
  EXPECT_THROW(RunTune(d), std::invalid_argument);
  d = HofDef("", 1);
  d.hall_of_fame_weight = 0.0;
  try {
    RunTune(d);
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("hall_of_fame_weight"), std::string::npos);
  }
}

}  // namespace
}  // namespace pitchlab
