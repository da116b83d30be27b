// A stream of another run is refused naming EVERY key that differs, each with the
// folder's value and this run's, which growth alone would extend the run, and what to do
// (experiments/run/stream/game_stream.h); the file is left as it was. End to end: the
// quick look with overrides, then the quick-start command, into one folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "base/text_file.h"
#include "experiments/run/stream/game_stream.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using testing::Contains;

// The message of opening `path` (holding `was`'s stream) for the run `now`.
std::string Refusal(const std::string& path, const Json& now) {
  try {
    GameStream stream(path, now, {"pairs"}, {"entrants"});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

Json RunHeader(std::int64_t pairs, double half, const std::string& second) {
  return {{"pairs", pairs},
          {"match", {{"half_duration", half}, {"substeps", 1}}},
          {"entrants", {"chaser", second}}};
}

TEST(DifferentRun, EveryDifferingKeyIsNamedWithBothValues) {
  const fs::path dir = testing::FreshTestDir("different_run");
  const std::string path = (dir / "games.jsonl").string();
  { GameStream stream(path, RunHeader(1, 15.0, "wall"), {"pairs"}, {"entrants"}); }
  const std::string before = ReadTextFile(path, "t");
  // More pairs (alone a growth) with a longer match and another second entrant.
  const std::string m = Refusal(path, RunHeader(4, 120.0, "idle"));
  for (const char* part :
       {"holds games of a different run", "3 keys differ",
        "'run.pairs': 1 in the folder, 4 in this run (a larger 'pairs' alone would "
        "extend the stored run)",
        "'run.match.half_duration': 15.0 in the folder, 120.0 in this run",
        "'run.entrants[1]': it was strategy 'wall', now 'idle'", "added at the end",
        "--out DIR", "delete '"}) {
    EXPECT_TRUE(Contains(m, part)) << "missing: " << part << "\n" << m;
  }
  EXPECT_FALSE(Contains(m, "never cut to fewer")) << m;
  EXPECT_EQ(ReadTextFile(path, "t"), before);
  // Fewer pairs alone: the one key, and why it cannot shrink.
  const std::string fewer = Refusal(path, RunHeader(0, 15.0, "wall"));
  EXPECT_TRUE(Contains(fewer, "1 key differs")) << fewer;
  EXPECT_TRUE(Contains(fewer,
                       "'run.pairs': 1 in the folder, 0 in this run (a run is extended "
                       "with more pairs, never cut to fewer)"))
      << fewer;
  // A key only one of them has.
  Json extra = RunHeader(1, 15.0, "wall");
  extra["seed"] = 3;
  const std::string added = Refusal(path, extra);
  EXPECT_TRUE(Contains(added, "'run.seed': (none) in the folder, 3 in this run"))
      << added;
  EXPECT_EQ(ReadTextFile(path, "t"), before);
}

// The README's quick look with overrides into a folder, then the quick-start command
// into it (before: "'run.pairs' differs ... never cut to fewer: it has 1, this run asks
// for 4", the one key named, and wrongly).
TEST(DifferentRun, TheQuickLookThenTheQuickStartNamesBothKeys) {
  const fs::path dir = testing::FreshTestDir("different_run");
  const std::string config =
      std::string(PITCHLAB_SOURCE_DIR) + "/experiments/quick_look.toml";
  const std::string out = (dir / "quick_look").string();
  ASSERT_EQ(testing::RunPitchlab("run " + config +
                                 " --pairs 1 --minutes 0.5 --quiet --out " + out)
                .exit_code,
            0);
  const std::string before = ReadTextFile(out + "/games.jsonl", "t");
  const auto r = testing::RunPitchlab("run " + config + " --quiet --out " + out, true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  for (const char* part :
       {"2 keys differ", "'run.pairs': 1 in the folder, 4 in this run",
        "'run.match.half_duration': 15.0 in the folder, 120.0 in this run",
        "a quick look needs its own folder"}) {
    EXPECT_TRUE(Contains(r.out, part)) << "missing: " << part << "\n" << r.out;
  }
  EXPECT_FALSE(Contains(r.out, "never cut to fewer")) << r.out;
  EXPECT_EQ(ReadTextFile(out + "/games.jsonl", "t"), before);
}

}  // namespace
}  // namespace pitchlab
