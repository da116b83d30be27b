// The generalized SPRT (llr.h, sprt.h).
//
// Reference LLRs: fastchess, app/tests/sprt_test.cpp (Disservin/fastchess), which
// implements fishtest's LLR_logistic / LLR_normalized (MLE via the secular equation,
// Van den Bergh) and checks them to two decimals. fastchess's Stats constructors are
// Stats(wins, losses, draws) and Stats(LL, LD, WL, DD, WD, WW); the pentanomial class 2
// is WL + DD. Bounds: fishtest shows alpha = beta = 0.05 tests as "(-2.94,2.94)".
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "experiments/stats/elo.h"
#include "experiments/stats/llr.h"
#include "experiments/stats/sprt.h"

namespace pitchlab::stats {
namespace {

// fastchess checks with doctest::Approx(x).epsilon(0.01): 1% relative.
void ExpectFastchess(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 0.01 * std::fabs(expected))
      << "fastchess value " << expected;
}

Trinomial Wld(std::int64_t wins, std::int64_t losses, std::int64_t draws) {
  return {.wins = wins, .draws = draws, .losses = losses};
}

Pentanomial FastchessPenta(std::int64_t ll, std::int64_t ld, std::int64_t wl,
                           std::int64_t dd, std::int64_t wd, std::int64_t ww) {
  return Pentanomial{{ll, ld, wl + dd, wd, ww}};
}

TEST(Llr, MatchesFastchessLogisticTrinomial) {
  ExpectFastchess(Llr(EloModel::kLogistic, 0.5, 2.5, Wld(21404, 21184, 40708)), -1.57);
  ExpectFastchess(Llr(EloModel::kLogistic, 0.0, 2.0, Wld(57433, 57030, 106593)), -2.59);
}

TEST(Llr, MatchesFastchessLogisticPentanomial) {
  ExpectFastchess(Llr(EloModel::kLogistic, 0.5, 2.5,
                      FastchessPenta(223, 9863, 20279, 1000, 10037, 246)),
                  -3.07);
  ExpectFastchess(Llr(EloModel::kLogistic, 0.0, 2.0,
                      FastchessPenta(871, 26175, 55003, 980, 26678, 821)),
                  -4.98);
}

TEST(Llr, MatchesFastchessNormalizedTrinomial) {
  ExpectFastchess(Llr(EloModel::kNormalized, 0.0, 2.0, Wld(36433, 36027, 68692)), 0.92);
  ExpectFastchess(Llr(EloModel::kNormalized, -1.75, 0.25, Wld(10871, 10650, 20431)),
                  2.30);
}

// fastchess's third normalized cases (all draws: 2.97; all WW: 2.94) are artefacts of
// its loose stopping rule (a 1e-4 change in probabilities that are ~1e-7 here). With
// all draws the empirical distribution (1e-3, 16700, 1e-3) has t = 0 exactly, so it is
// H0's own MLE and Gibbs' inequality forces LLR <= 0; the exact constrained maximum
// (found independently by a one-dimensional golden-section search, and by fishtest's
// LLRcalc.LLR_normalized run with a bisection root finder in place of scipy's brentq)
// is -3.4505397741. For all WW the same fishtest computation gives 2.0949545276.
TEST(Llr, DegenerateNormalizedCasesFollowFishtestNotFastchess) {
  const double all_draws = Llr(EloModel::kNormalized, 0.0, 5.0, Wld(0, 0, 16700));
  EXPECT_LE(all_draws, 0.0);
  EXPECT_NEAR(all_draws, -3.4505397741, 1e-8);
  EXPECT_NEAR(Llr(EloModel::kNormalized, 0.0, 5.0, FastchessPenta(0, 0, 0, 0, 0, 104)),
              2.0949545276, 1e-8);
}

TEST(Llr, MatchesFastchessNormalizedPentanomial) {
  ExpectFastchess(Llr(EloModel::kNormalized, 0.0, 2.0,
                      FastchessPenta(365, 16618, 36029, 200, 16974, 390)),
                  2.25);
  ExpectFastchess(Llr(EloModel::kNormalized, -1.75, 0.25,
                      FastchessPenta(127, 4883, 10311, 401, 5150, 104)),
                  3.01);
}

// The same cases to 1e-9, against fishtest's LLRcalc.py run with a bisection root
// finder (scipy unavailable here); also the example of stat_util.py's __main__
// (pentanomial [10789, 19328, 33806, 19402, 10543], elo0 -3, elo1 1).
TEST(Llr, MatchesFishtestsAlgorithmTightly) {
  EXPECT_NEAR(Llr(EloModel::kLogistic, 0.5, 2.5, Wld(21404, 21184, 40708)),
              -1.5718887926990, 1e-9);
  EXPECT_NEAR(Llr(EloModel::kLogistic, 0.0, 2.0,
                  FastchessPenta(871, 26175, 55003, 980, 26678, 821)),
              -4.9786728634512, 1e-9);
  EXPECT_NEAR(Llr(EloModel::kNormalized, 0.0, 2.0,
                  FastchessPenta(365, 16618, 36029, 200, 16974, 390)),
              2.2503677035511, 1e-9);
  EXPECT_NEAR(Llr(EloModel::kLogistic, -3.0, 1.0,
                  Pentanomial{{10789, 19328, 33806, 19402, 10543}}),
              2.1310678117850, 1e-9);
}

TEST(Llr, AgreesWithTheBrownianApproximationOnLargeSamples) {
  // Van den Bergh, GSPRT_approximation.pdf (fishtest LLR_alt2):
  // LLR ~ N (s1 - s0) (2 s - s0 - s1) / (2 var) for small Elo differences.
  const Pentanomial p{{871, 26175, 55983, 26678, 821}};
  const PentanomialSummary s = Summarize(p);
  const double s0 = EloToScore(0.0);
  const double s1 = EloToScore(2.0);
  const double approx = static_cast<double>(p.Pairs()) * (s1 - s0) *
                        (2.0 * s.elo.score - s0 - s1) / (2.0 * s.elo.sample_variance);
  EXPECT_NEAR(Llr(EloModel::kLogistic, 0.0, 2.0, p), approx, 0.01 * std::fabs(approx));
}

TEST(Llr, IsAntisymmetricInTheHypothesesAndInTheSides) {
  const Pentanomial p{{40, 210, 480, 230, 45}};
  for (EloModel model : {EloModel::kLogistic, EloModel::kNormalized}) {
    const double llr = Llr(model, -1.0, 3.0, p);
    EXPECT_NEAR(Llr(model, 3.0, -1.0, p), -llr, 1e-9);
    // Seen from B's side with the hypotheses mirrored, the evidence is the same.
    EXPECT_NEAR(Llr(model, 1.0, -3.0, Mirror(p)), llr, 1e-9);
  }
  const Trinomial t = Wld(300, 260, 440);
  EXPECT_NEAR(Llr(EloModel::kLogistic, 1.0, -3.0, Mirror(t)),
              Llr(EloModel::kLogistic, -1.0, 3.0, t), 1e-9);
}

TEST(Llr, IsZeroWithoutDataAndRejectsNegativeCounts) {
  EXPECT_EQ(Llr(EloModel::kLogistic, 0.0, 5.0, Pentanomial{}), 0.0);
  EXPECT_EQ(Llr(EloModel::kNormalized, 0.0, 5.0, Trinomial{}), 0.0);
  EXPECT_THROW(Llr(EloModel::kLogistic, 0.0, 5.0, Pentanomial{{1, -1, 0, 0, 0}}),
               std::invalid_argument);
  EXPECT_THROW(Llr(EloModel::kLogistic, 0.0, std::nan(""), Pentanomial{{1, 1, 1, 1, 1}}),
               std::invalid_argument);
}

TEST(Sprt, UsesWaldsBounds) {
  const Sprt sprt(SprtConfig{.elo0 = 0, .elo1 = 5, .alpha = 0.05, .beta = 0.05});
  EXPECT_NEAR(sprt.lower_bound(), -2.94, 0.005);
  EXPECT_NEAR(sprt.upper_bound(), 2.94, 0.005);
  EXPECT_DOUBLE_EQ(sprt.lower_bound(), std::log(0.05 / 0.95));
  const Sprt skewed(SprtConfig{.elo0 = 0, .elo1 = 5, .alpha = 0.01, .beta = 0.2});
  EXPECT_DOUBLE_EQ(skewed.lower_bound(), std::log(0.2 / 0.99));
  EXPECT_DOUBLE_EQ(skewed.upper_bound(), std::log(0.8 / 0.01));
  EXPECT_EQ(sprt.Decide(3.0), SprtStatus::kAcceptH1);
  EXPECT_EQ(sprt.Decide(-3.0), SprtStatus::kAcceptH0);
  EXPECT_EQ(sprt.Decide(2.9), SprtStatus::kContinue);
  EXPECT_STREQ(ToString(SprtStatus::kAcceptH1), "H1");
}

TEST(Sprt, StrongResultsAcceptH1AndWeakOnesH0) {
  const Sprt sprt(SprtConfig{.elo0 = 0, .elo1 = 20});
  // ~+100 Elo over 100 pairs.
  const SprtResult good = sprt.Evaluate(Pentanomial{{2, 8, 40, 30, 20}});
  EXPECT_GT(good.llr, good.upper_bound);
  EXPECT_EQ(good.status, SprtStatus::kAcceptH1);
  const SprtResult bad = sprt.Evaluate(Mirror(Pentanomial{{2, 8, 40, 30, 20}}));
  EXPECT_LT(bad.llr, bad.lower_bound);
  EXPECT_EQ(bad.status, SprtStatus::kAcceptH0);
  // A handful of pairs proves nothing yet.
  EXPECT_EQ(sprt.Evaluate(Pentanomial{{0, 1, 2, 1, 0}}).status, SprtStatus::kContinue);
  // Trinomial too.
  EXPECT_EQ(sprt.Evaluate(Wld(120, 40, 40)).status, SprtStatus::kAcceptH1);
  EXPECT_EQ(sprt.Evaluate(Wld(40, 120, 40)).status, SprtStatus::kAcceptH0);
}

TEST(Sprt, ResultsBetweenTheHypothesesTakeLonger) {
  // At the midpoint elo (10) the LLR drifts to neither side.
  const Sprt sprt(SprtConfig{.elo0 = 0, .elo1 = 20});
  const double s_mid = EloToScore(10.0);
  // 1000 pairs, no draws-in-pair structure: p(WW) etc. from independent games.
  const double w = s_mid;
  const double l = 1.0 - s_mid;
  const double probs[] = {l * l, 0.0, 2.0 * w * l, 0.0, w * w};
  Pentanomial p;
  for (int k = 0; k < 5; ++k) p.counts[k] = std::llround(1000.0 * probs[k]);
  EXPECT_EQ(sprt.Evaluate(p).status, SprtStatus::kContinue);
  EXPECT_LT(std::fabs(sprt.Llr(p)), 1.0);
}

TEST(Sprt, RejectsBadConfigsWithClearMessages) {
  const auto message = [](const SprtConfig& c) {
    try {
      Sprt s(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({.elo0 = 5, .elo1 = 5}).find("less than elo1"), std::string::npos);
  EXPECT_NE(message({.elo0 = 10, .elo1 = 5}).find("less than elo1"), std::string::npos);
  EXPECT_NE(message({.alpha = 0.0}).find("alpha"), std::string::npos);
  EXPECT_NE(message({.alpha = 1.0}).find("alpha"), std::string::npos);
  EXPECT_NE(message({.beta = -0.1}).find("beta"), std::string::npos);
  EXPECT_NE(message({.alpha = 0.6, .beta = 0.5}).find("alpha + beta"), std::string::npos);
  EXPECT_NE(message({.elo1 = INFINITY}).find("elo1"), std::string::npos);
  EXPECT_THROW(SprtTracker(SprtConfig{}, 0), std::invalid_argument);
}

// fishtest update_SPRT's overshoot bookkeeping, worked by hand:
//   llr 0.5 (1 sample): new high, jump 0.5: m1 = 0.5, sq1 = 0.25
//   llr 0.2 (2): neither a new high nor a new low
//   llr 0.9 (3): new high, jump 0.4: m1 = 0.9, sq1 = 0.41
//   => o1 = sq1 / m1 / 2 = 0.41 / 1.8; the upper bound moves down by it.
TEST(SprtTracker, EstimatesOvershootLikeFishtest) {
  SprtTracker tracker(SprtConfig{.elo0 = 0, .elo1 = 5});
  const double upper = tracker.sprt().upper_bound();
  const double lower = tracker.sprt().lower_bound();
  SprtResult r = tracker.Update(1, 0.5);
  EXPECT_NEAR(r.upper_bound, upper - 0.25 / 0.5 / 2.0, 1e-15);
  r = tracker.Update(2, 0.2);
  EXPECT_NEAR(r.upper_bound, upper - 0.25 / 0.5 / 2.0, 1e-15);
  r = tracker.Update(3, 0.9);
  EXPECT_NEAR(r.upper_bound, upper - 0.41 / 1.8, 1e-15);
  EXPECT_EQ(r.lower_bound, lower);
  // New low: -0.3 from ref0 = 0, m0 = -0.3, sq0 = 0.09, o0 = 0.09 / 0.3 / 2 = 0.15.
  r = tracker.Update(4, -0.3);
  EXPECT_NEAR(r.lower_bound, lower + 0.15, 1e-15);
  EXPECT_TRUE(tracker.overshoot_valid());
  // Same sample count again: nothing new.
  r = tracker.Update(4, -0.3);
  EXPECT_NEAR(r.lower_bound, lower + 0.15, 1e-15);
}

TEST(SprtTracker, DropsTheCorrectionWhenItsContractIsBroken) {
  SprtTracker tracker(SprtConfig{.elo0 = 0, .elo1 = 5}, /*batch_size=*/2);
  tracker.Update(2, 0.4);
  EXPECT_LT(tracker.Update(4, 0.8).upper_bound, tracker.sprt().upper_bound());
  // Off the batch grid: fishtest deletes the overshoot data for good.
  const SprtResult r = tracker.Update(5, 0.8);
  EXPECT_FALSE(tracker.overshoot_valid());
  EXPECT_EQ(r.upper_bound, tracker.sprt().upper_bound());
  EXPECT_EQ(tracker.Update(6, 0.9).upper_bound, tracker.sprt().upper_bound());

  SprtTracker purged(SprtConfig{.elo0 = 0, .elo1 = 5});
  purged.Update(1, 0.3);
  purged.Update(2, 0.6);
  purged.Update(1, 0.3);  // went backwards
  EXPECT_FALSE(purged.overshoot_valid());

  // Skipped batches keep the data but restart the references.
  SprtTracker skipped(SprtConfig{.elo0 = 0, .elo1 = 5});
  skipped.Update(1, 0.5);  // m1 = 0.5, sq1 = 0.25
  skipped.Update(4, 1.5);  // skip: ref0 = ref1 = 1.5, no jump recorded
  const SprtResult s = skipped.Update(5, 1.7);  // jump 0.2: m1 = 0.7, sq1 = 0.29
  EXPECT_TRUE(skipped.overshoot_valid());
  EXPECT_NEAR(s.upper_bound, skipped.sprt().upper_bound() - 0.29 / 0.7 / 2.0, 1e-15);
}

TEST(SprtTracker, StopsASequentialRunAtTheRightSide) {
  // Feed pairs one at a time from a fixed, strongly positive pattern.
  SprtTracker tracker(SprtConfig{.elo0 = 0, .elo1 = 10});
  Pentanomial cumulative;
  const int pattern[] = {3, 2, 4, 2, 3, 1, 3, 2, 4, 3};  // mean 2.7 half-points per pair
  SprtResult r;
  int pairs = 0;
  while (r.status == SprtStatus::kContinue && pairs < 2000) {
    ++cumulative.counts[pattern[pairs % 10]];
    ++pairs;
    r = tracker.Update(cumulative);
  }
  EXPECT_EQ(r.status, SprtStatus::kAcceptH1);
  EXPECT_LT(pairs, 200);
  EXPECT_LE(r.upper_bound, tracker.sprt().upper_bound());
}

}  // namespace
}  // namespace pitchlab::stats
