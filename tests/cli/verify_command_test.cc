// `pitchlab verify DIR` (experiments/run/stream/stream_verify.h): every record checked, K
// games chosen from the run's seed played again and compared with their lines, kept
// replays read and matched to their games' hashes; anything wrong is named and exits 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "base/text_file.h"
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
    const auto r = testing::RunPitchlab(
        "match --home chaser --away wall --games 6 --minutes 0.05 --seed 3 --quiet "
        "--keep-replays first:2 --out " +
        Out() + " --replay-dir " + Out() + "/replays");
    ASSERT_EQ(r.exit_code, 0) << r.out;
  }
  std::string Out() const { return (dir_ / "out").string(); }
  std::string Stream() const { return Out() + "/games.jsonl"; }
  testing::CliResult Verify(const std::string& args) const {
    return testing::RunPitchlab("verify " + args, /*merge_stderr=*/true);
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

}  // namespace
}  // namespace pitchlab
