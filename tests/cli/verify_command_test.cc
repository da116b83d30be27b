// `pitchlab verify DIR` (experiments/run/stream/stream_verify.h): every record checked, K
// games chosen from the run's seed played again and compared with their lines, kept
// replays read and matched to their games' hashes; anything wrong is named and exits 1.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "base/text_file.h"
#include "experiments/run/stream/stream_gzip.h"
#include "experiments/run/stream/stream_record.h"
#include "experiments/run/stream/stream_verify.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

using testing::Contains;

TEST(ChooseGames, IsAPureFunctionOfTheSeedAndPicksDistinctGames) {
  const std::vector<std::int64_t> a = ChooseGames(1000, 8, 42);
  EXPECT_EQ(a, ChooseGames(1000, 8, 42));
  EXPECT_NE(a, ChooseGames(1000, 8, 43));
  ASSERT_EQ(a.size(), 8u);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_LT(a[i - 1], a[i]);
  EXPECT_GE(a.front(), 0);
  EXPECT_LT(a.back(), 1000);
  EXPECT_EQ(ChooseGames(3, 8, 1), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_TRUE(ChooseGames(0, 8, 1).empty());
}

class VerifyCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTestDir("verify_command");
    const auto r = testing::RunPitchlab(Match());
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  std::string Out() const { return (dir_ / "out").string(); }
  std::string Stream() const { return Out() + "/games.jsonl"; }
  // The stream's lines, the header first.
  std::vector<std::string> Lines() const { return LinesOf(Stream()); }
  static std::vector<std::string> LinesOf(const std::string& path) {
    std::istringstream in(ReadTextFile(path, "stream"));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  void Write(const std::vector<std::string>& lines) const {
    std::string text;
    for (const std::string& l : lines) text += l + "\n";
    WriteFileAtomically(Stream(), text);
  }
  // A line with one field changed, resealed so that its checksum holds.
  static std::string Changed(const std::string& line, const std::string& key,
                             const nlohmann::ordered_json& value) {
    nlohmann::ordered_json game;
    EXPECT_EQ(OpenRecord(line, &game), "");
    game[key] = value;
    return SealRecord(game);
  }
  // The same match with other games: `args` in place of "--games 6 --seed 3".
  std::vector<std::string> OtherRun(const std::string& name,
                                    const std::string& args) const {
    const std::string out = (dir_ / name).string();
    const auto r =
        testing::RunPitchlab("match --home chaser --away wall --minutes 0.05 --quiet " +
                             args + " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return LinesOf(out + "/games.jsonl");
  }
  std::string Match() const {
    return "match --home chaser --away wall --games 6 --minutes 0.05 --seed 3 --quiet "
           "--keep-replays first:2 --out " +
           Out() + " --replay-dir " + Out() + "/replays";
  }
  testing::CliResult Verify(const std::string& args) const {
    return testing::RunPitchlab("verify " + args, /*merge_stderr=*/true);
  }
  // A small finished tuning run (CMA-ES over two parameters against two opponents, a
  // generation after another, then its validation) in dir_/NAME; returns its folder.
  std::string Tune(const std::string& name) const {
    const std::string out = (dir_ / name).string();
    const auto r = testing::RunPitchlab(
        "tune --strategy chaser --tune keeper_line,keeper_reach --against 'idle;wall' "
        "--minutes 0.01 --pairs-per-candidate 1 --budget-games 200 --validation-pairs 2 "
        "--quiet --threads 1 --out " +
        out);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return out;
  }
  fs::path dir_;
};

TEST_F(VerifyCommand, AGoodRunVerifies) {
  const auto r = Verify(Out() + " --games 3");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "6 games")) << r.out;
  EXPECT_TRUE(Contains(r.out, "played again: 3 game(s) chosen with seed 3")) << r.out;
  EXPECT_TRUE(Contains(r.out, "kept replays: 2 read")) << r.out;
  EXPECT_TRUE(Contains(r.out, "OK")) << r.out;
  // The same games every time: the choice is the run's seed's.
  EXPECT_EQ(Verify(Out() + " --games 3").out, r.out);
}

TEST_F(VerifyCommand, AGameWhoseLineWasRewrittenIsCaughtByPlayingItAgain) {
  std::istringstream in(ReadTextFile(Stream(), "stream"));
  std::string text, line;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == 4) {  // game 3: a new hash, resealed so that its checksum holds
      nlohmann::ordered_json game;
      ASSERT_EQ(OpenRecord(line, &game), "");
      game["hash"] = "0123456789abcdef";
      line = SealRecord(game);
    }
    text += line + "\n";
  }
  WriteFileAtomically(Stream(), text);
  const auto r = Verify(Out() + " --games 6");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:5: game 3 played again differs at 'hash'"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "FAILED: 1 problem(s)")) << r.out;
}

TEST_F(VerifyCommand, DamagedOrSwappedKeptReplaysAreCaught) {
  const std::string r0 = Out() + "/replays/job-0.pitchreplay";
  const std::string r1 = Out() + "/replays/job-1.pitchreplay";
  std::string bytes = ReadTextFile(r0, "replay");
  bytes[bytes.size() / 2] ^= 0x10;
  WriteFileAtomically(r0, bytes);
  auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "job-0.pitchreplay': bad checksum")) << r.out;
  fs::copy_file(r1, r0, fs::copy_options::overwrite_existing);  // game 1's replay as 0's
  r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "job-0.pitchreplay: match hash")) << r.out;
}

TEST_F(VerifyCommand, ADamagedLineIsNamedAndWhatCannotBeVerifiedIsAnError) {
  std::string text = ReadTextFile(Stream(), "stream");
  text[text.find("\"score\"", text.find('\n') + 1) + 9] ^= 1;  // in game 0's line
  WriteFileAtomically(Stream(), text);
  auto r = Verify(Stream() + " --games 2");  // the stream itself may be named
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:2: bad checksum")) << r.out;
  r = Verify((dir_ / "nothing").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.out, "no games.jsonl")) << r.out;
}

TEST_F(VerifyCommand, EveryGameIsCheckedAgainstTheSchedule) {
  auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "against the header's schedule of 6 games")) << r.out;
  // Game 2's line taken from the same match played with another seed: a good line,
  // well sealed, of the right job, but not this run's game.
  std::vector<std::string> lines = Lines();
  lines[3] = OtherRun("seed4", "--games 6 --seed 4")[3];
  Write(lines);
  r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:4: field 'seed' is ")) << r.out;
  EXPECT_TRUE(Contains(r.out, "a game of another run or seed")) << r.out;
  EXPECT_TRUE(Contains(r.out, "FAILED: 1 problem(s)")) << r.out;
}

TEST_F(VerifyCommand, ALineBeyondTheScheduleIsNotTheRunsGame) {
  // Game 6 of the same match made longer: a well-sealed line, beyond this run's 6.
  std::vector<std::string> lines = Lines();
  lines.push_back(OtherRun("longer", "--games 8 --seed 3")[7]);
  Write(lines);
  const auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "games.jsonl:8: game 6 is not in the run's schedule: the "
                       "header defines 6 games"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "says the run has 6 games, its stream holds 7")) << r.out;
}

TEST_F(VerifyCommand, EveryBadLineIsReportedNotOnlyTheFirst) {
  std::vector<std::string> lines = Lines();
  lines[2][lines[2].find("\"score\"") + 9] ^= 1;  // game 1: its checksum fails
  lines[4] = Changed(lines[4], "home", "idle");   // game 3: another team
  lines.insert(lines.begin() + 6, lines[5]);      // game 4 twice
  Write(lines);
  const auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:3: bad checksum")) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:5: field 'home' is \"idle\"")) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "games.jsonl:7: field 'job' is 4, but the lines before "
                       "reached job 4 already: a duplicated or misplaced line"))
      << r.out;
  // Game 5, after the duplicate, is good: the job numbers are followed on.
  EXPECT_FALSE(Contains(r.out, "games.jsonl:8:")) << r.out;
  // Game 1's kept replay has no good line to match; the manifest counts 6 games.
  EXPECT_TRUE(Contains(r.out, "job-1.pitchreplay: game 1 has no good line in the stream"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "FAILED: 5 problem(s)")) << r.out;
}

TEST_F(VerifyCommand, AMissingLineIsNamedAndManyProblemsAreCounted) {
  std::vector<std::string> lines = Lines();
  lines.erase(lines.begin() + 3);  // game 2
  for (int i = 0; i < 30; ++i) lines.push_back("not a record");
  Write(lines);
  const auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "games.jsonl:4: field 'job' is 3, expected 2: game 2 is "
                       "missing"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:8: not JSON")) << r.out;
  EXPECT_TRUE(Contains(r.out, "FAILED: 32 problem(s)")) << r.out;
  EXPECT_TRUE(Contains(r.out, "... and 12 more problem(s), not listed")) << r.out;
}

TEST_F(VerifyCommand, ACompressedStreamVerifiesAsThePlainOne) {
  const std::string plain = ReadTextFile(Stream(), "stream");
  auto r = testing::RunPitchlab("compress " + Out(), /*merge_stderr=*/true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl.gz: 6 games")) << r.out;
  const std::string gz = Out() + "/games.jsonl.gz";
  EXPECT_EQ(GunzipFile(gz), plain);
  // Byte-reproducible: no name, time 0 in its header; the same bytes when written again.
  const std::string bytes = ReadTextFile(gz, "gz");
  ASSERT_GT(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 3), std::string("\x1f\x8b\x08", 3));
  EXPECT_EQ(bytes.substr(3, 5), std::string(5, '\0'));  // no flags (no name), time 0
  ASSERT_EQ(testing::RunPitchlab("compress " + Out()).exit_code, 0);
  EXPECT_EQ(ReadTextFile(gz, "gz"), bytes);
  // Both forms there: they must agree.
  const std::string with_both = Verify(Out() + " --games 3").out;
  EXPECT_TRUE(Contains(with_both, "OK")) << with_both;
  // Only the compressed one: the same report, of games.jsonl.gz.
  fs::remove(Stream());
  r = Verify(Out() + " --games 3");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl.gz: 6 games")) << r.out;
  EXPECT_TRUE(Contains(r.out, "played again: 3 game(s) chosen with seed 3")) << r.out;
  EXPECT_TRUE(Contains(r.out, "kept replays: 2 read")) << r.out;
  // A damaged compressed file is refused, naming it.
  WriteFileAtomically(gz, bytes.substr(0, bytes.size() / 2));
  r = Verify(Out());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl.gz")) << r.out;
}

TEST_F(VerifyCommand, AStaleCompressedCopyAndADamagedStreamAreNotCompressedAway) {
  ASSERT_EQ(testing::RunPitchlab("compress " + Out()).exit_code, 0);
  std::vector<std::string> lines = Lines();
  lines.pop_back();  // the plain stream changed after it was compressed
  Write(lines);
  auto r = Verify(Out() + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl.gz: is not games.jsonl compressed")) << r.out;
  const std::string gz = ReadTextFile(Out() + "/games.jsonl.gz", "gz");
  lines[2] = "damaged";
  Write(lines);
  r = testing::RunPitchlab("compress " + Out(), /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:3: not JSON")) << r.out;
  EXPECT_EQ(ReadTextFile(Out() + "/games.jsonl.gz", "gz"), gz);  // left as it was
}

TEST_F(VerifyCommand, ARunResumesFromItsCompressedStream) {
  const std::string plain = ReadTextFile(Stream(), "stream");
  ASSERT_EQ(testing::RunPitchlab("compress " + Out()).exit_code, 0);
  fs::remove(Stream());
  const auto r = testing::RunPitchlab(Match(), /*merge_stderr=*/true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "resuming from")) << r.out;
  EXPECT_EQ(ReadTextFile(Stream(), "stream"), plain);  // every game taken, none played
  EXPECT_TRUE(
      Contains(ReadTextFile(Out() + "/manifest.json", "manifest"), "\"played\": 0"));
}

TEST_F(VerifyCommand, AResumeRefusesGamesBeyondItsSchedule) {
  std::vector<std::string> lines = Lines();
  lines.push_back(OtherRun("longer", "--games 8 --seed 3")[7]);  // a 7th, well sealed
  Write(lines);
  const std::string before = ReadTextFile(Stream(), "stream");
  const auto r = testing::RunPitchlab(Match(), /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(
      Contains(r.out, "games.jsonl:8: the stream holds 7 games, but this run has 6"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "refusing to resume onto them")) << r.out;
  EXPECT_EQ(ReadTextFile(Stream(), "stream"), before);  // untouched
}

TEST_F(VerifyCommand, AnSprtResumeRefusesGamesAfterItsDecision) {
  const std::string out = (dir_ / "sprt").string();
  const std::string test =
      "test --candidate chaser --baseline idle --elo0 0 --elo1 400 --minutes 0.05 "
      "--max-pairs 50 --seed 1 --quiet --out " +
      out;
  ASSERT_EQ(testing::RunPitchlab(test).exit_code, 0);
  std::vector<std::string> lines = LinesOf(out + "/games.jsonl");
  const std::int64_t decided = static_cast<std::int64_t>(lines.size()) - 1;
  ASSERT_LT(decided, 100) << "the test should decide before its last pair";
  auto r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // A line of the same schedule after the decision: another run's game.
  std::string text = ReadTextFile(out + "/games.jsonl", "stream");
  text += Changed(lines.back(), "job", decided) + "\n";
  WriteFileAtomically(out + "/games.jsonl", text);
  r = testing::RunPitchlab(test, /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(
      Contains(r.out, fmt::format("the stream holds {} games, but this run has {}",
                                  decided + 1, decided)))
      << r.out;
}

TEST_F(VerifyCommand, ATuningRunsResumeRefusesGamesAfterItsLast) {
  const std::string out = (dir_ / "tune").string();
  const std::string tune =
      "tune --strategy chaser --tune keeper_line --against idle --minutes 0.01 "
      "--budget-games 64 --validation-pairs 2 --quiet --threads 2 --out " +
      out;
  ASSERT_EQ(testing::RunPitchlab(tune).exit_code, 0);
  auto r = Verify(out + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "against the schedule the run's loop asks for")) << r.out;
  std::vector<std::string> lines = LinesOf(out + "/games.jsonl");
  const auto games = static_cast<std::int64_t>(lines.size()) - 1;
  std::string text = ReadTextFile(out + "/games.jsonl", "stream");
  text += Changed(lines.back(), "job", games) + "\n";
  WriteFileAtomically(out + "/games.jsonl", text);
  r = testing::RunPitchlab(tune, /*merge_stderr=*/true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(
      r.out,
      fmt::format("the stream holds {} games, but this run has {}", games + 1, games)))
      << r.out;
  EXPECT_EQ(ReadTextFile(out + "/games.jsonl", "stream"), text);  // untouched
}

// A tuning run's schedule depends on its games' results: verify runs its loop again,
// fed the stream's own lines instead of playing (stream_replay.h), and checks every line
// against the game the loop asks for there.
TEST_F(VerifyCommand, ATuningRunIsCheckedAgainstTheScheduleItsLoopAsksFor) {
  const std::string out = Tune("tune");
  const std::vector<std::string> lines = LinesOf(out + "/games.jsonl");
  const auto games = static_cast<std::int64_t>(lines.size()) - 1;
  ASSERT_GT(games, 100);
  const auto listing = [&] {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(out))
      files.push_back(e.path().string() + " " +
                      std::to_string(e.is_regular_file() ? e.file_size() : 0));
    std::sort(files.begin(), files.end());
    return files;
  };
  const std::vector<std::string> before = listing();
  const std::string stream = ReadTextFile(out + "/games.jsonl", "stream");
  const auto r = Verify(out + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, fmt::format("checked against the schedule the run's loop "
                                          "asks for, fed the stream's own results ({} "
                                          "games)",
                                          games)))
      << r.out;
  EXPECT_FALSE(Contains(r.out, "note:")) << r.out;
  // Read only: not a file made, changed or removed (no lock, no scratch folder).
  EXPECT_EQ(listing(), before);
  EXPECT_EQ(ReadTextFile(out + "/games.jsonl", "stream"), stream);
}

TEST_F(VerifyCommand, EveryTuningLineOfAnotherSeedOrTeamsIsReported) {
  const std::string out = Tune("tune");
  std::vector<std::string> lines = LinesOf(out + "/games.jsonl");
  nlohmann::ordered_json game;
  ASSERT_EQ(OpenRecord(lines[40], &game), "");
  const std::uint64_t seed = game["seed"].get<std::uint64_t>();
  lines[40] = Changed(lines[40], "seed", seed + 1);  // game 39: another seed
  ASSERT_EQ(OpenRecord(lines[120], &game), "");
  const nlohmann::ordered_json home = game["home"], away = game["away"];
  lines[120] = Changed(Changed(lines[120], "home", away), "away", home);  // swapped
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  WriteFileAtomically(out + "/games.jsonl", text);
  const auto r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, fmt::format("games.jsonl:41: field 'seed' is {}, the run's "
                                          "schedule has {} (game 39 is side",
                                          seed + 1, seed)))
      << r.out;
  EXPECT_TRUE(Contains(r.out, fmt::format("games.jsonl:121: field 'home' is {}, the "
                                          "run's schedule has {}",
                                          away.dump(), home.dump())))
      << r.out;
  // The loop went on with the planted lines' results: the lines after them are checked
  // too, and only the two planted ones are wrong.
  EXPECT_TRUE(Contains(r.out, "FAILED: 2 problem(s)")) << r.out;
}

TEST_F(VerifyCommand, ATuningStreamCutShortOrWithALineBeyondItsScheduleIsReported) {
  const std::string out = Tune("tune");
  const std::vector<std::string> lines = LinesOf(out + "/games.jsonl");
  const auto games = static_cast<std::int64_t>(lines.size()) - 1;
  const auto write = [&](const std::vector<std::string>& ls) {
    std::string text;
    for (const std::string& l : ls) text += l + "\n";
    WriteFileAtomically(out + "/games.jsonl", text);
  };
  // Cut before its last game: the loop asks for a game the stream does not hold.
  write({lines.begin(), lines.end() - 1});
  auto r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, fmt::format("games.jsonl: the run's schedule goes on past "
                                          "the stream's last game: its loop, fed the "
                                          "stream's {} games, asks for game {}",
                                          games - 1, games - 1)))
      << r.out;
  // The same stream without a manifest is a run still under way: a note, no problem.
  fs::rename(out + "/manifest.json", out + "/manifest.json.away");
  r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "an unfinished run (no manifest)")) << r.out;
  fs::rename(out + "/manifest.json.away", out + "/manifest.json");
  // A damaged line: the reading names it, and the loop cannot go on past it (the games
  // after it depend on its result): a note says how far the schedule was followed.
  std::vector<std::string> damaged = lines;
  damaged[50][damaged[50].find("\"score\"") + 9] ^= 1;
  write(damaged);
  r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "games.jsonl:51: bad checksum")) << r.out;
  EXPECT_TRUE(Contains(r.out, "the run's schedule is followed up to game 48 only"))
      << r.out;
  // A well-sealed line after the last game the loop asks for.
  std::vector<std::string> longer = lines;
  longer.push_back(Changed(lines.back(), "job", games));
  write(longer);
  r = Verify(out + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, fmt::format("games.jsonl:{}: game {} is not in the run's "
                                          "schedule: fed the stream's games, the run's "
                                          "loop asks for {} games",
                                          games + 2, games, games)))
      << r.out;
}

// A tuned library strategy's spec (its lib= and explicit arguments name every
// candidate) is not in the header: its schedule cannot be followed, and verify says so
// rather than reporting every line.
TEST_F(VerifyCommand, ATunedLibraryStrategysLinesAreCheckedAsLinesOnly) {
  const std::string out = (dir_ / "tune").string();
  const std::string lib =
      std::string(PITCHLAB_BINARY_DIR) + "/test_teams/plugin_plain.so";
  ASSERT_EQ(testing::RunPitchlab("tune --strategy 'plugin(lib=" + lib +
                                 ")' --tune speed --against idle --minutes 0.01 "
                                 "--pairs-per-candidate 1 --budget-games 40 "
                                 "--validation-pairs 2 --quiet --threads 1 --out " +
                                 out)
                .exit_code,
            0);
  const auto r = Verify(out + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "schedule: none to check")) << r.out;
  EXPECT_TRUE(Contains(r.out, "the tuned strategy is a library's")) << r.out;
}

TEST_F(VerifyCommand, TournamentsAndSweepsAreCheckedAgainstTheirSchedules) {
  const std::string gauntlet = (dir_ / "gauntlet").string();
  ASSERT_EQ(testing::RunPitchlab("tournament --entrants 'chaser;wall;idle' --pairs 1 "
                                 "--minutes 0.05 --quiet --gauntlet --out " +
                                 gauntlet)
                .exit_code,
            0);
  auto r = Verify(gauntlet + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "schedule of 4 games")) << r.out;
  const std::string robin = (dir_ / "robin").string();
  ASSERT_EQ(testing::RunPitchlab("tournament --entrants 'chaser;wall;idle' --pairs 1 "
                                 "--minutes 0.05 --quiet --out " +
                                 robin)
                .exit_code,
            0);
  r = Verify(robin + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "schedule of 6 games")) << r.out;
  // The round robin's game 4 (wall against idle) as the gauntlet's game 2.
  std::vector<std::string> lines = LinesOf(gauntlet + "/games.jsonl");
  lines[3] = Changed(LinesOf(robin + "/games.jsonl")[5], "job", 2);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  WriteFileAtomically(gauntlet + "/games.jsonl", text);
  r = Verify(gauntlet + " --games 0");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "games.jsonl:4: field 'encounter' is 2, the run's schedule "
                       "has 1"))
      << r.out;

  const std::string sweep = (dir_ / "sweep").string();
  WriteFileAtomically((dir_ / "sweep.toml").string(),
                      "kind = \"sweep\"\npairs = 1\nminutes = 0.05\n[sweep]\n"
                      "strategy = \"principle\"\nopponents = [\"wall\", \"idle\"]\n"
                      "[[sweep.params]]\nname = \"k1\"\nvalues = [0.25, 0.75]\n");
  ASSERT_EQ(testing::RunPitchlab("run " + (dir_ / "sweep.toml").string() +
                                 " --quiet --out " + sweep)
                .exit_code,
            0);
  r = Verify(sweep + " --games 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Contains(r.out, "schedule of 8 games")) << r.out;
}

}  // namespace
}  // namespace pitchlab
