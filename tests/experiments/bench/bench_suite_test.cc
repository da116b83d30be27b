// `pitchlab bench`'s suite (experiments/bench/bench_suite.h): every pairing of the
// built-in teams once, timed per repetition; the signature is the fold of the games'
// match hashes in schedule order, the same at any number of repetitions, and the text
// ends with it.
#include "experiments/bench/bench_suite.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "experiments/bench/bench_report.h"

namespace pitchlab {
namespace {

TEST(BenchSuite, EveryPairingIsTimedEachRepetitionAndTheSignatureIsStable) {
  BenchOptions o;
  o.minutes = 0.02;
  o.reps = 2;
  const BenchRun two = RunBenchSuite(o);
  const std::size_t n = two.pairings.size();
  ASSERT_GT(n, 0u);
  EXPECT_EQ(two.games, static_cast<std::int64_t>(2 * n));
  for (const BenchPairing& p : two.pairings) {
    EXPECT_EQ(p.game_seconds.size(), 2u) << p.home << " vs " << p.away;
    EXPECT_EQ(p.floor_seconds.size(), 2u);
  }
  EXPECT_EQ(two.pairings.front().home, two.pairings.front().away);  // self-pairings too
  o.reps = 1;
  const BenchRun one = RunBenchSuite(o);
  EXPECT_EQ(one.signature, two.signature);
  const std::string text = BenchText(o, one);
  const std::string last = fmt::format("signature {:016x}\n", one.signature);
  ASSERT_GE(text.size(), last.size());
  EXPECT_EQ(text.substr(text.size() - last.size()), last);
  EXPECT_EQ(BenchJson(o, one)["signature"], fmt::format("{:016x}", one.signature));
  EXPECT_FALSE(BenchJson(o, one).contains("speedup_2_threads"));
}

}  // namespace
}  // namespace pitchlab
