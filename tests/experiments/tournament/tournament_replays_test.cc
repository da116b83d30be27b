// Kept replays (issue 7): the selected games' replays are written, they are exactly the
// games in games.jsonl (same match hash), a resumed run fills in missing ones, and the
// commands expose it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/text_file.h"
#include "engine/replay.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/tournament/tournament.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pitchlab_replays_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string Slurp(const std::string& path) { return ReadTextFile(path, "test output"); }

std::vector<nlohmann::ordered_json> GameLines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<nlohmann::ordered_json> out;
  std::getline(in, line);  // header
  while (std::getline(in, line)) out.push_back(nlohmann::ordered_json::parse(line));
  return out;
}

// chaser scores against idle within seconds: games with goals beyond the first job.
struct TournamentRun {
  TournamentDef def;
  RunContext run;
};

TournamentRun Def(const std::string& out, const std::string& keep, int threads) {
  TournamentRun t;
  t.def.entrants = {"chaser", "idle"};
  t.run.pairs = 3;
  t.run.seed = 5;
  t.run.match.half_duration = 8.0;
  t.run.threads = threads;
  t.run.out_dir = out;
  t.run.progress = false;
  t.run.keep_replays = ReplaySelection::Parse(keep);
  return t;
}

TournamentResult RunTournament(const TournamentRun& t) {
  return pitchlab::RunTournament(t.def, t.run);
}

TEST(KeptReplays, TheSelectedGamesReplaysHaveTheirHashesInGamesJsonl) {
  const std::string dir = FreshDir("sel");
  // Game 0 by its index; the others only for a disallowed goal (with this seed and
  // these teams some games have one, some do not).
  const TournamentRun def = Def(dir, "first:1,disallowed", 2);
  const TournamentResult r = RunTournament(def);
  const auto games = GameLines(dir + "/games.jsonl");
  ASSERT_EQ(games.size(), 6u);
  int kept = 0, by_outcome = 0;
  for (const auto& g : games) {
    const std::int64_t job = g["job"].get<std::int64_t>();
    const std::string path = KeptReplayPath(dir + "/replays", job);
    const bool selected = def.run.keep_replays.Selects(job, FactsOf(g));
    ASSERT_EQ(std::filesystem::exists(path), selected) << path;
    if (!selected) continue;
    ++kept;
    by_outcome += job > 0;
    const Replay replay = ReadReplay(path);
    EXPECT_EQ(replay.match_hash, GameHash(g)) << path;
    EXPECT_EQ(replay.header.seed, g["seed"].get<std::uint64_t>());
    ASSERT_FALSE(replay.ticks.empty());
    EXPECT_EQ(replay.ticks.back().score[0], g["score"][0].get<int>());
    EXPECT_EQ(replay.ticks.back().score[1], g["score"][1].get<int>());
  }
  EXPECT_EQ(r.replays_kept, kept);
  EXPECT_GE(by_outcome, 1)
      << "no game was kept for its outcome: the re-play path is untested";
  EXPECT_LT(kept, 6) << "every game was kept: the selection is untested";
}

TEST(KeptReplays, AResumedRunWritesTheMissingOnesIdenticalToAFreshRun) {
  const std::string fresh = FreshDir("fresh"), resumed = FreshDir("resumed");
  RunTournament(Def(fresh, "all", 1));
  RunTournament(Def(resumed, "none", 2));
  EXPECT_FALSE(std::filesystem::exists(resumed + "/replays"));
  const TournamentResult again = RunTournament(Def(resumed, "all", 2));
  EXPECT_EQ(again.games_played, 0);
  EXPECT_EQ(again.replays_kept, 6);
  for (std::int64_t job = 0; job < 6; ++job) {
    const std::string a = KeptReplayPath(fresh + "/replays", job);
    const std::string b = KeptReplayPath(resumed + "/replays", job);
    ASSERT_TRUE(std::filesystem::exists(b)) << b;
    EXPECT_EQ(Slurp(a), Slurp(b)) << "job " << job;
  }
}

TEST(KeptReplays, NeedAnOutputFolderAndAMatchingHash) {
  TournamentRun def = Def("", "own_goals", 1);
  EXPECT_THROW(RunTournament(def), std::invalid_argument);
  const std::string dir = FreshDir("hash");
  Job job;
  job.index = 7;
  job.home = MakeEntrant("chaser");
  job.away = MakeEntrant("idle");
  job.seed = 3;
  MatchConfig config;
  config.half_duration = 2.0;
  job.match = std::make_shared<const MatchConfig>(config);
  EXPECT_THROW(WriteKeptReplay(job, 0x1234, dir), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(KeptReplayPath(dir, 7)));
}

TEST(KeptReplays, MatchCommandKeepsChosenGamesBesideReplayFile) {
  const std::string dir = FreshDir("match");
  const std::string file = dir + "/first.pitchreplay";
  std::filesystem::create_directories(dir);
  const auto r = testing::RunPitchlab(
      "match --home chaser --away idle --games 3 --minutes 0.1 "
      "--json --quiet --keep-replays jobs:1 --replay " +
      file + " --replay-dir " + dir + "/kept");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["games"].size(), 3u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/kept/job-0.pitchreplay"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/kept/job-2.pitchreplay"));
  const Replay kept = ReadReplay(dir + "/kept/job-1.pitchreplay");
  EXPECT_EQ(fmt::format("{:016x}", kept.match_hash),
            j["games"][1]["hash"].get<std::string>());
  const Replay first = ReadReplay(file);  // --replay still writes game 0
  EXPECT_EQ(fmt::format("{:016x}", first.match_hash),
            j["games"][0]["hash"].get<std::string>());
}

TEST(KeptReplays, AnSprtStoppedEarlyKeepsOnlyTheGamesItReported) {
  const std::string dir = FreshDir("sprt");
  const auto r = testing::RunPitchlab(
      "test --candidate chaser --baseline idle --elo0 0 --elo1 50 "
      "--minutes 0.1 --max-pairs 100 --json --quiet --threads 2 "
      "--keep-replays all --out " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto games = GameLines(dir + "/games.jsonl");
  ASSERT_LT(games.size(), 200u);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/replays")) {
    files += entry.path().extension() == ".pitchreplay";
  }
  EXPECT_EQ(files, games.size());
  for (const auto& g : games) {
    const Replay replay =
        ReadReplay(KeptReplayPath(dir + "/replays", g["job"].get<std::int64_t>()));
    EXPECT_EQ(replay.match_hash, GameHash(g));
  }
}

TEST(KeptReplays, ABadSelectionIsRefusedByTheCommand) {
  const auto r = testing::RunPitchlab(
      "tournament --entrants 'chaser;idle' --pairs 1 --minutes 0.1 "
      "--quiet --keep-replays bogus --out " +
          FreshDir("bad"),
      /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("unknown term 'bogus'"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pitchlab
