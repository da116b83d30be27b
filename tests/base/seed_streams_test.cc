// The random streams (base/seed_streams.h) are the numbers every game and tuning run
// already played is pinned by: each is stated here, so that changing one is a
// deliberate act that also changes this test (and every golden hash).
#include "base/seed_streams.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "base/rng.h"

namespace pitchlab {
namespace {

TEST(SeedStreamsTest, AGamesStreamsAreTheNumbersItsSeedWasAlwaysSplitBy) {
  EXPECT_EQ(kCameraNoiseStream, 1u);
  EXPECT_EQ(kHomeTeamStream, 2u);
  EXPECT_EQ(kAwayTeamStream, 3u);
  EXPECT_EQ(kRestartPlacementStream, 4u);
}

TEST(SeedStreamsTest, TheOptimizersStreamsSpellTheirNames) {
  EXPECT_EQ(kNloptStream, 0x6E6C6F7074ull);       // "nlopt"
  EXPECT_EQ(kRandomSearchStream, 0x72616E64ull);  // "rand"
  EXPECT_EQ(kSpsaStream, 0x73707361ull);          // "spsa"
  EXPECT_EQ(kCmaesStream, 0x636D61ull);           // "cma"
}

TEST(SeedStreamsTest, ARunSeedsStreamsAreUnchanged) {
  EXPECT_EQ(kLhsStream, 0x4C48535F53574545ull);  // "LHS_SWEE"
  EXPECT_EQ(kTuneSearchStream, 0x5EA4C4ull);
  EXPECT_EQ(kTuneReevalStream, 0x4EE7A1ull);
  EXPECT_EQ(kTuneValidationStream, 0x7A11DAull);
  EXPECT_EQ(kTuneOptimizerStream, 0x0F7ull);
  EXPECT_EQ(kVerifyStream, 0x564552494659ull);  // "VERIFY"
}

// Children of one seed must differ, or two parts of the program would draw the same
// numbers.
TEST(SeedStreamsTest, TheChildrenOfOneSeedAreDistinct) {
  const std::set<std::uint64_t> game = {kCameraNoiseStream, kHomeTeamStream,
                                        kAwayTeamStream, kRestartPlacementStream};
  EXPECT_EQ(game.size(), 4u);
  const std::set<std::uint64_t> optimizer = {kNloptStream, kRandomSearchStream,
                                             kSpsaStream, kCmaesStream};
  EXPECT_EQ(optimizer.size(), 4u);
  const std::set<std::uint64_t> run = {kLhsStream,           kTuneSearchStream,
                                       kTuneReevalStream,    kTuneValidationStream,
                                       kTuneOptimizerStream, kVerifyStream};
  EXPECT_EQ(run.size(), 6u);
}

// What a stream gives depends on SeedFor (base/rng.h) too, as pinned as the table.
TEST(SeedStreamsTest, TheSeedOfAStreamIsPinned) {
  EXPECT_EQ(SeedFor(1, kCameraNoiseStream), 0xf6fd763335daa183ull);
  EXPECT_EQ(SeedFor(1, kLhsStream), 0xb3a95d76ac8b40dbull);
}

}  // namespace
}  // namespace pitchlab
