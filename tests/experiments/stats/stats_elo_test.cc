// Elo, nElo, intervals and LOS from trinomial and pentanomial counts.
//
// Reference values: fastchess, app/tests/elo_test.cpp (Disservin/fastchess; its Stats
// constructors are Stats(wins, losses, draws) and Stats(LL, LD, WL, DD, WD, WW), and it
// prints two decimals); cutechess, projects/lib/src/elo.cpp (the LOS formula) with the
// worked example from the TalkChess thread "Calculating the LOS (likelihood of
// superiority) from results" (Laskos, 22 Jan 2014).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "experiments/stats/elo.h"
#include "experiments/stats/pentanomial.h"
#include "experiments/stats/trinomial.h"

namespace pitchlab::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// fastchess's expectations are printed to two decimals.
constexpr double kTwoDecimals = 0.0051;

TEST(ScoreToElo, IsTheLogisticCurve) {
  EXPECT_EQ(ScoreToElo(0.5), 0.0);
  EXPECT_FALSE(std::signbit(ScoreToElo(0.5)));
  // 0.75 is 3:1 odds, 400 log10(3) Elo; 10:1 odds is 400 Elo by definition.
  EXPECT_NEAR(ScoreToElo(0.75), 400.0 * std::log10(3.0), 1e-12);
  EXPECT_NEAR(ScoreToElo(10.0 / 11.0), 400.0, 1e-10);
  for (double s : {0.01, 0.2, 0.37, 0.6, 0.93}) {
    EXPECT_NEAR(ScoreToElo(1.0 - s), -ScoreToElo(s), 1e-10) << s;
    EXPECT_NEAR(EloToScore(ScoreToElo(s)), s, 1e-15) << s;
  }
  EXPECT_EQ(ScoreToElo(1.0), kInf);
  EXPECT_EQ(ScoreToElo(0.0), -kInf);
  EXPECT_EQ(EloToScore(kInf), 1.0);
  EXPECT_EQ(EloToScore(-kInf), 0.0);
  EXPECT_THROW(ScoreToElo(1.01), std::invalid_argument);
  EXPECT_THROW(ScoreToElo(-0.01), std::invalid_argument);
  EXPECT_THROW(ScoreToElo(std::nan("")), std::invalid_argument);
}

TEST(Trinomial, MatchesFastchessEloWdl2) {
  // fastchess "EloWDL 2": Stats(136, 96, 111): nElo 49.77 +- 36.77, Elo 40.70 +- 30.43,
  // LOS 99.60 %.
  const TrinomialSummary s =
      Summarize(Trinomial{.wins = 136, .draws = 111, .losses = 96});
  EXPECT_NEAR(s.elo.nelo, 49.77, kTwoDecimals);
  EXPECT_NEAR(0.5 * (s.elo.nelo_ci95.hi - s.elo.nelo_ci95.lo), 36.77, kTwoDecimals);
  EXPECT_NEAR(s.elo.elo, 40.70, kTwoDecimals);
  EXPECT_NEAR(s.elo.elo_error95, 30.43, kTwoDecimals);
  EXPECT_NEAR(s.elo.los, 0.9960, 0.000051);
  EXPECT_EQ(s.elo.games, 343);
  EXPECT_NEAR(s.draw_ratio, 111.0 / 343.0, 1e-15);
}

TEST(Trinomial, MatchesFastchessEloWdl1And3) {
  // fastchess "EloWDL 1": Stats(76, 89, 123): nElo -20.76 +- 40.13, LOS 15.53 %.
  const TrinomialSummary a = Summarize(Trinomial{.wins = 76, .draws = 123, .losses = 89});
  EXPECT_NEAR(a.elo.nelo, -20.76, kTwoDecimals);
  EXPECT_NEAR(0.5 * (a.elo.nelo_ci95.hi - a.elo.nelo_ci95.lo), 40.13, kTwoDecimals);
  EXPECT_NEAR(a.elo.los, 0.1553, 0.000051);
  // fastchess "EloWDL 3": Stats(34, 356, 0): nElo -508.44 +- 34.48.
  const TrinomialSummary b = Summarize(Trinomial{.wins = 34, .draws = 0, .losses = 356});
  EXPECT_NEAR(b.elo.nelo, -508.44, kTwoDecimals);
  EXPECT_NEAR(0.5 * (b.elo.nelo_ci95.hi - b.elo.nelo_ci95.lo), 34.48, kTwoDecimals);
}

TEST(Trinomial, LosFromWinsAndLossesMatchesThePublishedExample) {
  // TalkChess (Laskos): W 5975, L 6077, D 26894 gives LOS 0.176424 (exact binomial);
  // the normal approximation cutechess uses is within 1e-4 of it.
  const TrinomialSummary s =
      Summarize(Trinomial{.wins = 5975, .draws = 26894, .losses = 6077});
  EXPECT_NEAR(s.los_wins_losses, 0.176424329, 1e-4);
  // The formula itself: Phi(-102 / sqrt(12052)).
  EXPECT_NEAR(s.los_wins_losses, 0.5 * std::erfc(102.0 / std::sqrt(2.0 * 12052.0)),
              1e-15);
  // Draws do not enter it.
  EXPECT_EQ(
      Summarize(Trinomial{.wins = 5975, .draws = 0, .losses = 6077}).los_wins_losses,
      s.los_wins_losses);
  EXPECT_EQ(Summarize(Trinomial{.wins = 0, .draws = 7, .losses = 0}).los_wins_losses,
            0.5);
}

TEST(Pentanomial, MatchesFastchessEloPentanomial1) {
  // fastchess "EloPentanomial 1": Stats(LL 34, LD 54, WL 31, DD 32, WD 64, WW 75):
  // nElo 57.94 +- 28.28, Elo 55.58 +- 27.65, LOS 100.00 %.
  const PentanomialSummary s = Summarize(Pentanomial{{34, 54, 31 + 32, 64, 75}});
  EXPECT_NEAR(s.elo.nelo, 57.94, kTwoDecimals);
  EXPECT_NEAR(0.5 * (s.elo.nelo_ci95.hi - s.elo.nelo_ci95.lo), 28.28, kTwoDecimals);
  EXPECT_NEAR(s.elo.elo, 55.58, kTwoDecimals);
  EXPECT_NEAR(s.elo.elo_error95, 27.65, kTwoDecimals);
  EXPECT_GT(s.elo.los, 0.99995);
  EXPECT_EQ(s.elo.samples, 290);
  EXPECT_EQ(s.elo.games, 580);
}

TEST(Pentanomial, MatchesFastchessEloPentanomial2And3) {
  // "EloPentanomial 2": Stats(332, 433, 457, 41, 333, 334): nElo -9.17 +- 10.96,
  // Elo -8.64 +- 10.33, LOS 5.05 %.
  const PentanomialSummary a = Summarize(Pentanomial{{332, 433, 457 + 41, 333, 334}});
  EXPECT_NEAR(a.elo.nelo, -9.17, kTwoDecimals);
  EXPECT_NEAR(0.5 * (a.elo.nelo_ci95.hi - a.elo.nelo_ci95.lo), 10.96, kTwoDecimals);
  EXPECT_NEAR(a.elo.elo, -8.64, kTwoDecimals);
  EXPECT_NEAR(a.elo.elo_error95, 10.33, kTwoDecimals);
  EXPECT_NEAR(a.elo.los, 0.0505, 0.000051);
  // "EloPentanomial 3": Stats(7895, 8757, 5485, 200, 568, 9999): nElo -19.01 +- 2.65,
  // Elo -21.04 +- 2.95.
  const PentanomialSummary b =
      Summarize(Pentanomial{{7895, 8757, 5485 + 200, 568, 9999}});
  EXPECT_NEAR(b.elo.nelo, -19.01, kTwoDecimals);
  EXPECT_NEAR(0.5 * (b.elo.nelo_ci95.hi - b.elo.nelo_ci95.lo), 2.65, kTwoDecimals);
  EXPECT_NEAR(b.elo.elo, -21.04, kTwoDecimals);
  EXPECT_NEAR(b.elo.elo_error95, 2.95, kTwoDecimals);
}

TEST(Pentanomial, NeloHalfWidthDependsOnlyOnThePairCount) {
  // nElo is linear in the score with slope 1 / sigma, so its interval is
  // +- z / sqrt(2 N) * 800 / ln 10 whatever the data (N = pairs).
  for (const Pentanomial& p :
       {Pentanomial{{3, 10, 40, 12, 5}}, Pentanomial{{1, 30, 9, 20, 10}}}) {
    const PentanomialSummary s = Summarize(p);
    const double expected = kZ95 / std::sqrt(2.0 * 70.0) * kNeloPerT;
    EXPECT_NEAR(0.5 * (s.elo.nelo_ci95.hi - s.elo.nelo_ci95.lo), expected, 1e-9);
  }
}

TEST(EloSummary, SwappingSidesNegatesEverything) {
  const Trinomial t{.wins = 50, .draws = 31, .losses = 27};
  const TrinomialSummary a = Summarize(t);
  const TrinomialSummary b = Summarize(Mirror(t));
  EXPECT_NEAR(b.elo.score, 1.0 - a.elo.score, 1e-15);
  EXPECT_NEAR(b.elo.elo, -a.elo.elo, 1e-9);
  EXPECT_NEAR(b.elo.elo_ci95.lo, -a.elo.elo_ci95.hi, 1e-9);
  EXPECT_NEAR(b.elo.nelo, -a.elo.nelo, 1e-9);
  EXPECT_NEAR(b.elo.los, 1.0 - a.elo.los, 1e-12);
  EXPECT_NEAR(b.los_wins_losses, 1.0 - a.los_wins_losses, 1e-12);

  const Pentanomial p{{4, 11, 30, 19, 9}};
  const PentanomialSummary c = Summarize(p);
  const PentanomialSummary d = Summarize(Mirror(p));
  EXPECT_NEAR(d.elo.elo, -c.elo.elo, 1e-9);
  EXPECT_NEAR(d.elo.elo_ci95.hi, -c.elo.elo_ci95.lo, 1e-9);
  EXPECT_NEAR(d.elo.nelo, -c.elo.nelo, 1e-9);
  EXPECT_NEAR(d.elo.los, 1.0 - c.elo.los, 1e-12);
  EXPECT_GT(c.elo.elo, 0.0);
}

TEST(EloSummary, EvenScoreIsZeroElo) {
  const TrinomialSummary t = Summarize(Trinomial{.wins = 12, .draws = 5, .losses = 12});
  EXPECT_EQ(t.elo.elo, 0.0);
  EXPECT_EQ(t.elo.nelo, 0.0);
  EXPECT_EQ(t.elo.los, 0.5);
  EXPECT_NEAR(t.elo.elo_ci95.lo, -t.elo.elo_ci95.hi, 1e-9);
  const PentanomialSummary p = Summarize(Pentanomial{{2, 5, 9, 5, 2}});
  EXPECT_EQ(p.elo.elo, 0.0);
  EXPECT_EQ(p.elo.los, 0.5);
}

TEST(EloSummary, IntervalShrinksLikeOneOverRootN) {
  const Pentanomial base{{3, 8, 20, 12, 6}};
  Pentanomial four_times;
  for (int k = 0; k < 5; ++k) four_times.counts[k] = 4 * base.counts[k];
  const PentanomialSummary a = Summarize(base);
  const PentanomialSummary b = Summarize(four_times);
  EXPECT_NEAR(b.elo.score, a.elo.score, 1e-15);
  EXPECT_NEAR(b.elo.score_stderr, 0.5 * a.elo.score_stderr, 1e-15);
  EXPECT_LT(b.elo.elo_error95, 0.55 * a.elo.elo_error95);
  EXPECT_GT(b.elo.elo_error95, 0.45 * a.elo.elo_error95);
  // The interval contains the estimate.
  EXPECT_LT(a.elo.elo_ci95.lo, a.elo.elo);
  EXPECT_GT(a.elo.elo_ci95.hi, a.elo.elo);
}

TEST(EloSummary, PairingRemovesSeedVariance) {
  // A seed that decides the game gives WL pairs: the pentanomial sees no variance at
  // all (every pair scores 1), the trinomial sees coin flips.
  const PentanomialSummary paired = Summarize(Pentanomial{{0, 0, 40, 0, 0}});
  EXPECT_EQ(paired.elo.sample_variance, 0.0);
  // No spread, but not certainty: the exact zero-spread interval (elo.h).
  EXPECT_GT(paired.elo.elo_error95, 0.0);
  EXPECT_TRUE(std::isfinite(paired.elo.elo_error95));
  EXPECT_EQ(paired.level_pair_ratio, 1.0);
  const TrinomialSummary games =
      Summarize(Trinomial{.wins = 40, .draws = 0, .losses = 40});
  EXPECT_NEAR(games.elo.sample_variance, 0.25, 1e-15);
  EXPECT_GT(games.elo.elo_error95, 50.0);
}

TEST(EloSummary, PerfectScoresAreInfiniteNotInvented) {
  const PentanomialSummary all_won = Summarize(Pentanomial{{0, 0, 0, 0, 10}});
  EXPECT_EQ(all_won.elo.score, 1.0);
  EXPECT_EQ(all_won.elo.elo, kInf);
  // The lower end is the exact bound of 10 pairs all won: score >= 0.025^(1/10).
  EXPECT_NEAR(all_won.elo.score_ci95.lo, std::pow(0.025, 0.1), 1e-15);
  EXPECT_EQ(all_won.elo.score_ci95.hi, 1.0);
  EXPECT_TRUE(std::isfinite(all_won.elo.elo_ci95.lo));
  EXPECT_EQ(all_won.elo.elo_ci95.hi, kInf);
  EXPECT_EQ(all_won.elo.elo_error95, kInf);
  EXPECT_EQ(all_won.elo.nelo, kInf);
  EXPECT_EQ(all_won.elo.los, 1.0);
  const TrinomialSummary all_lost =
      Summarize(Trinomial{.wins = 0, .draws = 0, .losses = 3});
  EXPECT_EQ(all_lost.elo.elo, -kInf);
  EXPECT_EQ(all_lost.elo.los, 0.0);
  // One draw among wins: finite estimate, upper end clipped at score 1 (infinite Elo).
  const TrinomialSummary nearly =
      Summarize(Trinomial{.wins = 9, .draws = 1, .losses = 0});
  EXPECT_TRUE(std::isfinite(nearly.elo.elo));
  EXPECT_EQ(nearly.elo.score_ci95.hi, 1.0);
  EXPECT_EQ(nearly.elo.elo_ci95.hi, kInf);
}

TEST(EloSummary, AllDrawsIsZeroWithNoSpread) {
  const TrinomialSummary s = Summarize(Trinomial{.wins = 0, .draws = 16700, .losses = 0});
  EXPECT_EQ(s.elo.elo, 0.0);
  EXPECT_EQ(s.elo.nelo, 0.0);
  EXPECT_EQ(s.elo.los, 0.5);
  EXPECT_EQ(s.draw_ratio, 1.0);
  // 16700 games all drawn: an interval of a few thousandths around 0.5, not zero.
  EXPECT_GT(s.elo.score_ci95.hi - s.elo.score_ci95.lo, 0.0);
  EXPECT_LT(s.elo.score_ci95.hi - s.elo.score_ci95.lo, 0.001);
  EXPECT_NEAR(s.elo.score_ci95.lo + s.elo.score_ci95.hi, 1.0, 1e-15);
}

// Zero spread: the Clopper-Pearson bound on the outcomes never seen, q = 1 -
// 0.025^(1/n), and the score's range [0, 1] give [v (1 - q), v + (1 - v) q].
TEST(EloSummary, ZeroSpreadSamplesGetAnExactIntervalNotAZeroWidthOne) {
  // 4 pairs, all drawn (DD: class 2): "0.50 [0.50, 0.50]" before.
  const PentanomialSummary drawn = Summarize(Pentanomial{{0, 0, 4, 0, 0}});
  const double q4 = 1.0 - std::pow(0.025, 0.25);
  EXPECT_EQ(drawn.elo.score, 0.5);
  EXPECT_NEAR(drawn.elo.score_ci95.lo, 0.5 * (1.0 - q4), 1e-15);
  EXPECT_NEAR(drawn.elo.score_ci95.hi, 0.5 + 0.5 * q4, 1e-15);
  EXPECT_NEAR(drawn.elo.score_ci95.lo, 0.1988, 1e-4);
  EXPECT_NEAR(drawn.elo.score_ci95.hi, 0.8012, 1e-4);
  EXPECT_LT(drawn.elo.elo_ci95.lo, 0.0);
  EXPECT_GT(drawn.elo.elo_ci95.hi, 0.0);
  EXPECT_NEAR(drawn.elo.elo_ci95.lo, -drawn.elo.elo_ci95.hi, 1e-9);
  // 8 pairs all won (a 100% gauntlet row): "[1.00, 1.00]" before.
  const PentanomialSummary won = Summarize(Pentanomial{{0, 0, 0, 0, 8}});
  EXPECT_NEAR(won.elo.score_ci95.lo, std::pow(0.025, 1.0 / 8), 1e-15);
  EXPECT_NEAR(won.elo.score_ci95.lo, 0.6306, 1e-4);
  EXPECT_EQ(won.elo.score_ci95.hi, 1.0);
  // All lost, games (trinomial): the mirror image.
  const TrinomialSummary lost = Summarize(Trinomial{.wins = 0, .draws = 0, .losses = 5});
  EXPECT_EQ(lost.elo.score_ci95.lo, 0.0);
  EXPECT_NEAR(lost.elo.score_ci95.hi, 1.0 - std::pow(0.025, 0.2), 1e-15);
  // More samples, narrower; one sample, nearly the whole range.
  EXPECT_LT(Summarize(Pentanomial{{0, 0, 40, 0, 0}}).elo.score_ci95.hi,
            drawn.elo.score_ci95.hi);
  EXPECT_NEAR(UnseenShareBound95(1), 0.975, 1e-15);
  EXPECT_THROW(UnseenShareBound95(0), std::invalid_argument);
  // With any spread the normal interval is unchanged: score +- z * stderr.
  const PentanomialSummary spread = Summarize(Pentanomial{{0, 0, 3, 1, 0}});
  const double half = kZ95 * spread.elo.score_stderr;
  EXPECT_GT(half, 0.0);
  EXPECT_EQ(spread.elo.score_ci95.lo, spread.elo.score - half);
  EXPECT_EQ(spread.elo.score_ci95.hi, spread.elo.score + half);
}

TEST(Pentanomial, PairIndexFollowsTheFishtestOrder) {
  EXPECT_EQ(PairIndex(0.0, 0.0), 0);  // LL
  EXPECT_EQ(PairIndex(0.0, 0.5), 1);  // LD
  EXPECT_EQ(PairIndex(0.5, 0.0), 1);  // DL
  EXPECT_EQ(PairIndex(1.0, 0.0), 2);  // WL
  EXPECT_EQ(PairIndex(0.5, 0.5), 2);  // DD
  EXPECT_EQ(PairIndex(0.5, 1.0), 3);  // DW
  EXPECT_EQ(PairIndex(1.0, 1.0), 4);  // WW
  Pentanomial p;
  p.AddPair(1.0, 0.5);
  p.AddPair(0.0, 1.0);
  p.AddPair(0.5, 0.5);
  EXPECT_EQ(p.counts, (std::array<std::int64_t, 5>{0, 0, 2, 1, 0}));
  EXPECT_EQ(p.Pairs(), 3);
  EXPECT_THROW(PairIndex(0.25, 0.0), std::invalid_argument);
  EXPECT_THROW(p.AddPair(1.0, 2.0), std::invalid_argument);
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EloSummary, RejectsBadCountsWithClearMessages) {
  EXPECT_NE(MessageOf([] {
              Summarize(Trinomial{.wins = 3, .draws = -1, .losses = 0});
            }).find("draws = -1"),
            std::string::npos);
  EXPECT_NE(MessageOf([] { Summarize(Trinomial{}); }).find("no games"),
            std::string::npos);
  EXPECT_NE(MessageOf([] {
              Summarize(Pentanomial{{0, 0, 0, -2, 1}});
            }).find("WD+DW"),
            std::string::npos);
  EXPECT_NE(MessageOf([] { Summarize(Pentanomial{}); }).find("no pairs"),
            std::string::npos);
  EXPECT_THROW(SummarizeScore(1.2, 0.1, 10, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(SummarizeScore(0.5, -0.1, 10, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(SummarizeScore(0.5, 0.1, 0, 1, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab::stats
