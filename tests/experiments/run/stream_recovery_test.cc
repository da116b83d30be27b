// The game stream trusts nothing it reads back (experiments/run/stream/stream_record.h,
// stream_reader.h, game_stream.h): every line carries a CRC-32; a resumed run keeps the
// records before the first bad one, says which file and line, keeps what it cut off,
// and ends byte-identical to an undisturbed run; a record that parses but fails its
// checksum is never used; errors name the file, the line and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "base/text_file.h"
#include "experiments/run/stream/stream_reader.h"
#include "experiments/run/stream/stream_record.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

using testing::Contains;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(StreamRecord, SealedLinesOpenAndAnyChangeIsCaught) {
  const Json record = {{"job", 3}, {"score", {1, 0}}};
  const std::string line = SealRecord(record);
  EXPECT_TRUE(line.starts_with(R"({"job":3,"score":[1,0],"crc":")")) << line;
  Json back;
  EXPECT_EQ(OpenRecord(line, &back), "");
  EXPECT_EQ(back, record);
  std::string edited = line;
  edited[edited.find("[1,0]") + 1] = '9';  // the score 9-0, still valid JSON
  EXPECT_TRUE(Contains(OpenRecord(edited, &back), "bad checksum"));
  EXPECT_TRUE(Contains(OpenRecord(record.dump(), &back), "no checksum"));
  EXPECT_TRUE(Contains(OpenRecord(line.substr(0, 10), &back), "not JSON"));
  Json empty = Json::object();
  EXPECT_EQ(OpenRecord(SealRecord(empty), &back), "");
  EXPECT_TRUE(back.empty());
}

class StreamRecovery : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::FreshTestDir("stream_recovery"); }
  // Six short games into OUT/games.jsonl (a rerun resumes them).
  testing::CliResult Play(const std::string& out) const {
    return testing::RunPitchlab(
        "match --home chaser --away wall --games 6 --minutes 0.05 "
        "--seed 5 --threads 2 --quiet --out " +
            (dir_ / out).string(),
        /*merge_stderr=*/true);
  }
  std::string Stream(const std::string& out) const {
    return (dir_ / out / "games.jsonl").string();
  }
  std::string Read(const std::string& path) const { return ReadTextFile(path, "stream"); }
  void Write(const std::string& path, const std::string& text) const {
    WriteFileAtomically(path, text);
  }
  fs::path dir_;
};

TEST_F(StreamRecovery, ADamagedMiddleLineKeepsTheLinesBeforeItAndTheRunEndsIdentical) {
  ASSERT_EQ(Play("a").exit_code, 0);
  const std::string good = Read(Stream("a"));
  std::vector<std::string> lines = Lines(good);
  ASSERT_EQ(lines.size(), 7u);                      // header + 6 games
  lines[3][lines[3].find("\"score\":[") + 9] ^= 1;  // one bit of game 2's score
  Write(Stream("a"), Join(lines));
  const auto again = Play("a");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(Contains(again.out, "games.jsonl:4: bad checksum")) << again.out;
  EXPECT_TRUE(Contains(again.out, "the 2 games before it are kept")) << again.out;
  EXPECT_EQ(Read(Stream("a")), good);  // the damaged games were played again
  // What was cut off is kept, not lost.
  const std::string cut = Stream("a") + ".cut-at-line-4";
  ASSERT_TRUE(fs::exists(cut));
  EXPECT_EQ(Lines(Read(cut)).size(), 4u);
  EXPECT_TRUE(Contains(again.out, cut)) << again.out;
}

TEST_F(StreamRecovery, ATornLastLineIsCutAndPlayedAgain) {
  ASSERT_EQ(Play("a").exit_code, 0);
  const std::string good = Read(Stream("a"));
  Write(Stream("a"), good.substr(0, good.size() - 40));  // a kill mid-write
  const auto again = Play("a");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_TRUE(Contains(again.out, "games.jsonl:7: torn last line")) << again.out;
  EXPECT_EQ(Read(Stream("a")), good);
  EXPECT_FALSE(fs::exists(Stream("a") + ".cut-at-line-7"));  // nothing worth keeping
}

TEST_F(StreamRecovery, ALineThatParsesButFailsItsChecksumIsNeverUsed) {
  ASSERT_EQ(Play("a").exit_code, 0);
  std::vector<std::string> lines = Lines(Read(Stream("a")));
  Json game;
  ASSERT_EQ(OpenRecord(lines[2], &game), "");
  game["score"] = {99, 0};  // an edited score, the line still valid JSON
  lines[2] = game.dump();
  lines[2].insert(lines[2].size() - 1, R"(,"crc":"00000000")");
  Write(Stream("a"), Join(lines));
  StreamReader reader(Stream("a"));
  EXPECT_TRUE(reader.Next(&game));
  EXPECT_FALSE(reader.Next(&game));
  EXPECT_EQ(reader.games(), 1);
  EXPECT_TRUE(Contains(reader.problem(), Stream("a") + ":3: bad checksum"))
      << reader.problem();
}

TEST_F(StreamRecovery, ErrorsInRecordsNameTheFileTheLineAndTheField) {
  ASSERT_EQ(Play("a").exit_code, 0);
  const std::vector<std::string> good = Lines(Read(Stream("a")));
  struct Case {
    std::string key;
    Json value;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"job", "1", "field 'job' must be an integer"},
      {"job", 7, "field 'job' is 7, expected 1"},
      {"score", {99, 0}, "field 'stats.home.goals' is"},
      {"hash", "xyz", "field 'hash' must be 16 lowercase hex digits"},
      {"side", 2, "field 'side' must be an integer in [0, 1]"},
      {"home", "", "field 'home' must be a non-empty string"},
      {"forfeit", Json{{"team", "nobody"}}, "field 'forfeit.team' must be"},
      {"forfeit", Json{{"team", "away"}, {"tick", -1}, {"reason", "x"}},
       "in field 'forfeit': field 'tick'"}};
  for (const Case& c : cases) {
    std::vector<std::string> lines = good;
    Json game;
    ASSERT_EQ(OpenRecord(lines[2], &game), "");
    game[c.key] = c.value;
    lines[2] = SealRecord(game);  // a valid checksum: the fields themselves are checked
    Write(Stream("a"), Join(lines));
    StreamReader reader(Stream("a"));
    while (reader.Next(&game)) {
    }
    EXPECT_EQ(reader.games(), 1) << c.key;
    EXPECT_TRUE(Contains(reader.problem(), Stream("a") + ":3: " + c.expected))
        << c.key << ": " << reader.problem();
  }
}

TEST_F(StreamRecovery, AForfeitWithItsFieldsIsAValidRecord) {
  ASSERT_EQ(Play("a").exit_code, 0);
  Json game;
  ASSERT_EQ(OpenRecord(Lines(Read(Stream("a")))[1], &game), "");
  game["forfeit"] = {{"team", "home"}, {"tick", 120}, {"reason", "time-out"}};
  Json back;
  ASSERT_EQ(OpenRecord(SealRecord(game), &back), "");  // sealed like every line
  EXPECT_EQ(GameLineError(back, 0), "");
  EXPECT_EQ(back["forfeit"]["tick"], 120);
}

TEST_F(StreamRecovery, AStreamWithoutChecksumsIsRefusedAndLeftAlone) {
  ASSERT_EQ(Play("a").exit_code, 0);
  std::vector<std::string> lines = Lines(Read(Stream("a")));
  for (std::string& line : lines) {  // as a version-1 build wrote it
    Json j;
    ASSERT_EQ(OpenRecord(line, &j), "");
    if (j.contains("version")) j["version"] = 1;
    line = j.dump();
  }
  Write(Stream("a"), Join(lines));
  const std::string before = Read(Stream("a"));
  try {
    StreamReader reader(Stream("a"));
    FAIL() << "a version-1 stream was read";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), Stream("a") + ":1:")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "predates checksums")) << e.what();
  }
  const auto again = Play("a");
  EXPECT_NE(again.exit_code, 0);
  EXPECT_TRUE(Contains(again.out, "predates checksums")) << again.out;
  EXPECT_EQ(Read(Stream("a")), before);
}

TEST_F(StreamRecovery, AHeaderCutShortByAFullDiskIsStartedOver) {
  ASSERT_EQ(Play("a").exit_code, 0);
  const std::string good = Read(Stream("a"));
  Write(Stream("a"), good.substr(0, 30));  // what a disk full mid-header leaves
  const auto again = Play("a");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(Read(Stream("a")), good);
  // But a file that is not the start of this run's header is refused, untouched.
  Write(Stream("a"), "something else");
  EXPECT_NE(Play("a").exit_code, 0);
  EXPECT_EQ(Read(Stream("a")), "something else");
}

TEST_F(StreamRecovery, AStreamThatIsALinkIsRefused) {
  ASSERT_EQ(Play("a").exit_code, 0);
  fs::create_directories(dir_ / "b");
  fs::create_symlink(Stream("a"), Stream("b"));
  const std::string before = Read(Stream("a"));
  const auto r = Play("b");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.out, "symbolic link")) << r.out;
  EXPECT_EQ(Read(Stream("a")), before);
}

}  // namespace
}  // namespace pitchlab
