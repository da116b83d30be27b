// The build's signature pinned: the bench suite's games (experiments/bench/
// bench_suite.h), played once without the timing, must hash to the value committed in
// tests/experiments/bench/signature.txt, so that a change of the games is always
// deliberate and named in its commit. BenchSignature is the number `pitchlab bench`
// prints, and it moves with any change of the games (here: another match condition).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/match_config.h"
#include "experiments/bench/bench_suite.h"

namespace pitchlab {
namespace {

const char* const kSignatureFile =
    PITCHLAB_SOURCE_DIR "/tests/experiments/bench/signature.txt";

// The file's one line that is neither empty nor a # comment.
std::string PinnedSignature() {
  std::ifstream in(kSignatureFile);
  std::string line, value;
  int values = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    value = line;
    ++values;
  }
  EXPECT_EQ(values, 1) << kSignatureFile << " must hold exactly one signature line";
  return value;
}

TEST(BenchSignature, IsTheCommittedOne) {
  const std::string pinned = PinnedSignature();
  ASSERT_EQ(pinned.size(), 16u)
      << kSignatureFile << ": '" << pinned << "' is not 16 hex digits";
  const std::string now = fmt::format("{:016x}", BenchSignature(5.0, MatchConfig{}, 2));
  EXPECT_EQ(now, pinned) << "the bench suite's games changed: signature " << now
                         << ", committed " << pinned
                         << ". If the change is deliberate, write the new signature into "
                         << kSignatureFile << " and name the change in the commit.";
}

TEST(BenchSignature, IsWhatBenchPrintsAndMovesWithTheGames) {
  BenchOptions o;
  o.minutes = 0.02;
  o.reps = 1;
  const std::uint64_t printed = RunBenchSuite(o).signature;
  EXPECT_EQ(BenchSignature(0.02, MatchConfig{}, 1), printed);
  EXPECT_EQ(BenchSignature(0.02, MatchConfig{}, 2), printed);  // any number of threads
  MatchConfig other;
  other.decision_hz = 50.0;  // another match condition: other games
  EXPECT_NE(BenchSignature(0.02, other, 2), printed);
}

}  // namespace
}  // namespace pitchlab
