// What a sweep answers (experiments/kinds/sweep/sweep_best.h): pooling by weights with
// independent standard errors, the best point and the points within noise of it, marks,
// bounds; and the slices design's points.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/kinds/sweep/sweep_best.h"
#include "experiments/kinds/sweep/sweep_points.h"
#include "experiments/stats/distributions.h"

namespace pitchlab {
namespace {

// An encounter row with goal difference `m` whose t-interval over `n` pairs has
// standard error `se`.
nlohmann::ordered_json Row(double m, double se, int n) {
  const double half = stats::StudentTQuantile(0.975, n - 1) * se;
  return {{"pairs", n}, {"goal_diff", m}, {"goal_diff_ci95", {m - half, m + half}}};
}

TEST(SweepAnswer, PoolingWeightsTheMeansAndAddsTheVariances) {
  const PooledValue v =
      PoolRows({Row(1.0, 0.2, 50), Row(-1.0, 0.4, 50)}, {3.0, 1.0}, "goal_diff");
  EXPECT_NEAR(v.value, 0.75 * 1.0 + 0.25 * -1.0, 1e-12);
  EXPECT_NEAR(v.se, std::sqrt(0.75 * 0.75 * 0.04 + 0.25 * 0.25 * 0.16), 1e-12);
  // Welch-Satterthwaite degrees of freedom: a single heavy term keeps them near 49.
  const double va = 0.75 * 0.75 * 0.04, vb = 0.25 * 0.25 * 0.16;
  EXPECT_NEAR(v.dof, (va + vb) * (va + vb) / (va * va / 49 + vb * vb / 49), 1e-9);
  EXPECT_NEAR(v.hi - v.value, stats::StudentTQuantile(0.975, v.dof) * v.se, 1e-12);
  // One opponent with 5 pairs: the encounter's own t interval, not a normal one.
  const PooledValue few = PoolRows({Row(1.0, 0.5, 5)}, {1.0}, "goal_diff");
  EXPECT_NEAR(few.dof, 4.0, 1e-12);
  EXPECT_NEAR(few.hi - few.value, stats::StudentTQuantile(0.975, 4) * 0.5, 1e-12);
  // One pair: no spread, an unbounded interval.
  const PooledValue one = PoolRows(
      {{{"pairs", 1}, {"goal_diff", 2.0}, {"goal_diff_ci95", {nullptr, nullptr}}}}, {1.0},
      "goal_diff");
  EXPECT_TRUE(std::isinf(one.se));
  EXPECT_THROW(PoolRows({Row(0, 1, 5)}, {1.0, 1.0}, "goal_diff"), std::invalid_argument);
}

TEST(SweepAnswer, ScoreErrorsComeFromThePairScores) {
  // Pentanomial [0, 0, 2, 0, 2]: pair scores 0.5, 0.5, 1, 1 -> mean 0.75, sd 0.2887.
  const nlohmann::ordered_json row = {{"pairs", 4},
                                      {"score", 0.75},
                                      {"score_ci95", {0.47, 1.0}},  // clamped: not used
                                      {"pentanomial", {0, 0, 2, 0, 2}}};
  const RowEstimate e = EstimateOfRow(row, "score");
  EXPECT_EQ(e.mean, 0.75);
  EXPECT_NEAR(e.se, std::sqrt(1.0 / 12.0) / 2.0, 1e-12);
  EXPECT_EQ(e.dof, 3.0);
  const PooledValue v = PoolRows({row, row}, {1.0, 1.0}, "score");
  EXPECT_NEAR(v.se, std::sqrt(0.5) * e.se, 1e-12);
  EXPECT_NEAR(v.dof, 6.0, 1e-9);
  EXPECT_THROW(EstimateOfRow(row, "elo"), std::invalid_argument);
}

TEST(SweepAnswer, TiesUnboundedErrorsAndGaps) {
  const std::vector<double> x = {0.0, 0.5, 1.0};
  // An exact tie with no spread stays within noise (a mirror match has se 0).
  const std::vector<PooledValue> tie = {
      {1.0, 1, 1, 0.0, INFINITY}, {1.0, 1, 1, 0.0, INFINITY}, {0.0, 0, 0, 0.0, INFINITY}};
  const BestOfGroup t = BestInGroup("k", {0, 1, 2}, x, tie, std::nullopt);
  EXPECT_EQ(t.within_noise, (std::vector<int>{0, 1}));
  // An unbounded standard error (one pair) keeps a far worse point in.
  const std::vector<PooledValue> unbounded = {
      {1.0, 0, 0, 0.1, 9}, {-5.0, 0, 0, INFINITY, 1}, {0.0, 0, 0, 0.1, 9}};
  EXPECT_EQ(BestInGroup("k", {0, 1, 2}, x, unbounded, std::nullopt).within_noise,
            (std::vector<int>{0, 1}));
  // Within noise at both ends, clearly worse between: gaps, and a mark between is out.
  const std::vector<double> x5 = {0.0, 0.25, 0.5, 0.75, 1.0};
  const std::vector<PooledValue> gapped = {{1.0, 0, 0, 0.1, 99},
                                           {0.0, 0, 0, 0.1, 99},
                                           {0.0, 0, 0, 0.1, 99},
                                           {0.0, 0, 0, 0.1, 99},
                                           {0.95, 0, 0, 0.1, 99}};
  const BestOfGroup g = BestInGroup("k", {0, 1, 2, 3, 4}, x5, gapped, 0.5);
  EXPECT_EQ(g.within_noise, (std::vector<int>{0, 4}));
  EXPECT_EQ(g.lo, 0.0);
  EXPECT_EQ(g.hi, 1.0);
  EXPECT_FALSE(g.contiguous);
  EXPECT_FALSE(g.mark_inside);
  EXPECT_TRUE(BestInGroup("k", {0, 1, 2, 3, 4}, x5, gapped, 0.0).mark_inside);
  EXPECT_FALSE(
      BestInGroup("k", {0, 1, 2, 3, 4}, x5, gapped, -0.5).mark_inside);  // off the grid
}

TEST(SweepAnswer, BestAndThePointsWithinNoiseOfIt) {
  // x: 0, 0.25, 0.5, 0.75, 1; values peak at 0.5; 0.25 and 0.75 within noise, the ends
  // not.
  const std::vector<double> x = {0.0, 0.25, 0.5, 0.75, 1.0};
  const std::vector<PooledValue> pooled = {{0.0, 0, 0, 0.1, INFINITY},
                                           {0.9, 0, 0, 0.1, INFINITY},
                                           {1.0, 0, 0, 0.1, INFINITY},
                                           {0.8, 0, 0, 0.1, INFINITY},
                                           {0.2, 0, 0, 0.1, INFINITY}};
  // Given in another order: the group is sorted by x.
  const BestOfGroup b = BestInGroup("k1", {4, 2, 0, 3, 1}, x, pooled, 0.75);
  EXPECT_EQ(b.points, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(b.best, 2);
  EXPECT_EQ(b.best_value, 0.5);
  EXPECT_EQ(b.within_noise, (std::vector<int>{1, 2, 3}));  // 1.0 - 0.8 < 1.96 * 0.141
  EXPECT_EQ(b.lo, 0.25);
  EXPECT_EQ(b.hi, 0.75);
  EXPECT_TRUE(b.mark_inside);
  EXPECT_FALSE(b.on_bound);
  EXPECT_NEAR(b.resolution, 1.959963984540054 * std::sqrt(2.0) * 0.1, 1e-12);
  EXPECT_FALSE(BestInGroup("k1", {0, 1, 2, 3, 4}, x, pooled, 0.95).mark_inside);
  // A rising curve: the best is on the bound.
  const std::vector<PooledValue> rising = {{0.0, 0, 0, 0.1, INFINITY},
                                           {0.5, 0, 0, 0.1, INFINITY},
                                           {1.0, 0, 0, 0.1, INFINITY},
                                           {1.5, 0, 0, 0.1, INFINITY},
                                           {2.0, 0, 0, 0.1, INFINITY}};
  const BestOfGroup r = BestInGroup("k1", {0, 1, 2, 3, 4}, x, rising, std::nullopt);
  EXPECT_EQ(r.best, 4);
  EXPECT_TRUE(r.on_bound);
  EXPECT_EQ(r.within_noise, (std::vector<int>{4}));
  EXPECT_FALSE(r.mark_inside);
  // Ties go to the lower point index, not the lower value: point 3 has the smallest x.
  const std::vector<double> shuffled = {0.5, 0.75, 1.0, 0.0, 0.25};
  const std::vector<PooledValue> flat(5, PooledValue{1.0, 0, 0, 0.1, 99});
  const BestOfGroup f = BestInGroup("k1", {0, 1, 2, 3, 4}, shuffled, flat, std::nullopt);
  EXPECT_EQ(f.best, 0);
  EXPECT_EQ(f.points, (std::vector<int>{3, 4, 0, 1, 2}));
}

TEST(SweepSlices, EachParameterAloneThroughTheBase) {
  SweepParam a;
  a.name = "a";
  a.values = {1, 2, 3};
  SweepParam b;
  b.name = "b";
  b.values = {10, 20};
  const auto pts = SlicePoints({a, b}, {2, 15});
  ASSERT_EQ(pts.size(), 5u);
  EXPECT_EQ(pts[0], (std::pair<int, std::vector<double>>{0, {1, 15}}));
  EXPECT_EQ(pts[2], (std::pair<int, std::vector<double>>{0, {3, 15}}));
  EXPECT_EQ(pts[3], (std::pair<int, std::vector<double>>{1, {2, 10}}));
  EXPECT_EQ(pts[4], (std::pair<int, std::vector<double>>{1, {2, 20}}));
}

}  // namespace
}  // namespace pitchlab
