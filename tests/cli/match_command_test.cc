// End-to-end runs of `pitchlab match`, `pitchlab strategies` and `pitchlab replay`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

using testing::RunPitchlab;

TEST(MatchCommand, JsonHasTheDocumentedShape) {
  const auto r = RunPitchlab(
      "match --home chaser --away idle --games 2 --minutes 0.5 --seed 5 --json --threads "
      "2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["games"].size(), 2u);
  for (const auto& g : j["games"]) {
    EXPECT_TRUE(g["seed"].is_number_unsigned());
    ASSERT_EQ(g["score"].size(), 2u);
    for (const char* side : {"home", "away"}) {
      const auto& s = g["stats"][side];
      for (const char* key :
           {"goals", "own_goals", "disallowed_goals", "fouls", "fouls_total",
            "stalemates", "possession", "passes", "shots", "mode_share"}) {
        EXPECT_TRUE(s.contains(key)) << side << " lacks " << key;
      }
    }
    EXPECT_EQ(g["hash"].get<std::string>().size(), 16u);
    // Possession shares add up to one once anybody controlled the ball.
    const double p = g["stats"]["home"]["possession"].get<double>() +
                     g["stats"]["away"]["possession"].get<double>();
    EXPECT_TRUE(p == 0.0 || std::abs(p - 1.0) < 1e-9) << p;
  }
  EXPECT_EQ(j["summary"]["games"], 2);
  EXPECT_NE(j["games"][0]["hash"], j["games"][1]["hash"]);
}

TEST(MatchCommand, SameSeedSameOutputWhateverTheThreads) {
  const std::string args =
      "match --home chaser --away random --games 4 --minutes 0.25 --seed 9 --json";
  const auto one = RunPitchlab(args + " --threads 1");
  const auto two = RunPitchlab(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0);
  EXPECT_EQ(one.out, two.out);
}

// The seed contract (experiments/run/job.h): `match --games 2N --seed S` plays the N
// side-swapped pairs of `tournament --entrants 'A;B' --pairs N --seed S`, game for game.
TEST(MatchCommand, PlaysTheGamesOfATwoEntrantTournament) {
  const std::string dir = ::testing::TempDir() + "/pitchlab_match_vs_tournament";
  std::filesystem::remove_all(dir);
  const auto m = RunPitchlab(
      "match --home principle --away 'random(interval=5)' --games 6 --minutes 0.3 --seed "
      "41 "
      "--json --quiet");
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const auto t = RunPitchlab(
      "tournament --entrants 'principle;random(interval=5)' --pairs 3 --minutes 0.3 "
      "--seed 41 "
      "--quiet --out " +
      dir);
  ASSERT_EQ(t.exit_code, 0) << t.out;
  const auto games = nlohmann::json::parse(m.out)["games"];
  std::ifstream in(dir + "/games.jsonl");
  std::string line;
  std::getline(in, line);  // the header
  std::size_t n = 0;
  std::set<std::string> hashes;
  for (; std::getline(in, line); ++n) {
    const auto g = nlohmann::json::parse(line);
    ASSERT_LT(n, games.size());
    EXPECT_EQ(g["hash"], games[n]["hash"]) << "game " << n;
    EXPECT_EQ(g["seed"], games[n]["seed"]) << "game " << n;
    EXPECT_EQ(g["home"], games[n]["home"]) << "game " << n;
    EXPECT_EQ(g["score"], games[n]["score"]) << "game " << n;
    hashes.insert(g["hash"].get<std::string>());
  }
  EXPECT_EQ(n, 6u);
  EXPECT_EQ(hashes.size(), 6u);  // six different games: seeds and sides differ
  // Pairs share a seed with sides swapped.
  for (std::size_t i = 0; i < games.size(); i += 2) {
    EXPECT_EQ(games[i]["seed"], games[i + 1]["seed"]);
    EXPECT_EQ(games[i]["home"], games[i + 1]["away"]);
  }
  std::filesystem::remove_all(dir);
}

TEST(MatchCommand, TablePrintsEveryStatistic) {
  const auto r = RunPitchlab("match --home chaser --away idle --minutes 0.25");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* row : {"goals", "own_goals", "fouls_total", "possession_pct", "passes",
                          "shots", "match hash"}) {
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  }
}

TEST(MatchCommand, UnknownStrategyIsAClearError) {
  const auto r = RunPitchlab("match --home chasr --away idle", /*merge_stderr=*/true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("chasr"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("chaser"), std::string::npos) << r.out;  // the suggestion
}

TEST(MatchCommand, BadOptionValueIsRejected) {
  const auto r = RunPitchlab("match --home chaser --away idle --games 0", true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("--games"), std::string::npos) << r.out;
}

TEST(ReplayCommand, WritesAndExportsAReplay) {
  const std::string dir = ::testing::TempDir();
  const std::string file = dir + "/e2e.pitchreplay";
  const auto m =
      RunPitchlab("match --home chaser --away chaser --minutes 0.2 --replay " + file);
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const auto s = RunPitchlab("replay " + file);
  ASSERT_EQ(s.exit_code, 0) << s.out;
  EXPECT_NE(s.out.find("720 ticks"), std::string::npos) << s.out;  // 0.2 min at 60 Hz
  const auto e = RunPitchlab("replay " + file + " --jsonl -");
  ASSERT_EQ(e.exit_code, 0);
  std::istringstream lines(e.out);
  std::string line;
  int n = 0;
  double top_speed = 0.0;
  while (std::getline(lines, line)) {
    ASSERT_TRUE(nlohmann::json::accept(line)) << line;
    if (n > 0) {  // a tick line: the velocities beside the positions
      const auto j = nlohmann::json::parse(line);
      ASSERT_EQ(j.at("ball_vel").size(), 2u) << line;
      ASSERT_EQ(j.at("robot_vel").at("away").size(), 5u) << line;
      for (const auto& v : j.at("robot_vel").at("home")) {
        top_speed =
            std::max(top_speed, std::hypot(v[0].get<double>(), v[1].get<double>()));
      }
    }
    ++n;
  }
  EXPECT_EQ(n, 721);
  EXPECT_GT(top_speed, 0.5);  // the chasers ran
  // The hash printed by `match` is the replay's.
  const auto pos = m.out.find("match hash ");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_NE(s.out.find(m.out.substr(pos + 11, 16)), std::string::npos);
}

// A file the version 3 writer made (tests/engine/replay_v3/) still reads and exports
// (without velocities), and the summary says it has none. (Its re-simulation is
// tests/experiments/run/replay_resimulate_test.cc's, on a match of this build: a
// committed file replays only on the toolchain that made it.)
TEST(ReplayCommand, AVersion3FileReadsAndSaysItHasNoVelocities) {
  const std::string file =
      std::string(PITCHLAB_SOURCE_DIR) + "/tests/engine/replay_v3/match.pitchreplay";
  const auto s = RunPitchlab("replay " + file);
  ASSERT_EQ(s.exit_code, 0) << s.out;
  EXPECT_NE(s.out.find("(a version 3 replay: its ticks carry no velocities)"),
            std::string::npos)
      << s.out;
  EXPECT_NE(s.out.find("36 ticks"), std::string::npos) << s.out;
  const auto e = RunPitchlab("replay " + file + " --jsonl -");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  EXPECT_EQ(e.out.find("_vel"), std::string::npos);
  EXPECT_NE(e.out.find("\"version\":3"), std::string::npos);
}

TEST(ReplayCommand, CorruptFileIsAClearError) {
  const std::string file = ::testing::TempDir() + "/corrupt.pitchreplay";
  std::ofstream(file) << "not a replay";
  const auto r = RunPitchlab("replay " + file, true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
}

TEST(StrategiesCommand, ListsEveryStrategyWithParameters) {
  const auto r = RunPitchlab("strategies --json");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  std::set<std::string> names;
  for (const auto& s : j) {
    names.insert(s["name"]);
    for (const auto& p : s["params"]) {
      for (const char* k : {"name", "type", "default", "unit", "help", "tunable"}) {
        EXPECT_TRUE(p.contains(k)) << s["name"] << "." << p["name"] << " lacks " << k;
      }
    }
  }
  for (const char* n : {"chaser", "idle", "random", "wall"})
    EXPECT_TRUE(names.count(n)) << n;
}

}  // namespace
}  // namespace pitchlab
