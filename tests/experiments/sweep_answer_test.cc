// What a sweep answers (experiments/kinds/sweep_best.h): pooling by weights with
// independent standard errors, the best point and the points within noise of it, marks,
// bounds; and the slices design's points.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/kinds/sweep_best.h"
#include "experiments/kinds/sweep_points.h"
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
  const PooledValue v = PoolRows({Row(1.0, 0.2, 50), Row(-1.0, 0.4, 50)}, {3.0, 1.0}, "goal_diff");
  EXPECT_NEAR(v.value, 0.75 * 1.0 + 0.25 * -1.0, 1e-12);
  EXPECT_NEAR(v.se, std::sqrt(0.75 * 0.75 * 0.04 + 0.25 * 0.25 * 0.16), 1e-12);
  EXPECT_NEAR(v.hi - v.value, 1.959963984540054 * v.se, 1e-12);
  // One pair: no spread, an unbounded interval.
  const PooledValue one = PoolRows({{{"pairs", 1}, {"goal_diff", 2.0},
                                     {"goal_diff_ci95", {nullptr, nullptr}}}},
                                   {1.0}, "goal_diff");
  EXPECT_TRUE(std::isinf(one.se));
  EXPECT_THROW(PoolRows({Row(0, 1, 5)}, {1.0, 1.0}, "goal_diff"), std::invalid_argument);
}

TEST(SweepAnswer, BestAndThePointsWithinNoiseOfIt) {
  // x: 0, 0.25, 0.5, 0.75, 1; values peak at 0.5; 0.25 and 0.75 within noise, the ends not.
  const std::vector<double> x = {0.0, 0.25, 0.5, 0.75, 1.0};
  const std::vector<PooledValue> pooled = {
      {0.0, 0, 0, 0.1}, {0.9, 0, 0, 0.1}, {1.0, 0, 0, 0.1}, {0.8, 0, 0, 0.1}, {0.2, 0, 0, 0.1}};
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
  const std::vector<PooledValue> rising = {
      {0.0, 0, 0, 0.1}, {0.5, 0, 0, 0.1}, {1.0, 0, 0, 0.1}, {1.5, 0, 0, 0.1}, {2.0, 0, 0, 0.1}};
  const BestOfGroup r = BestInGroup("k1", {0, 1, 2, 3, 4}, x, rising, std::nullopt);
  EXPECT_EQ(r.best, 4);
  EXPECT_TRUE(r.on_bound);
  EXPECT_EQ(r.within_noise, (std::vector<int>{4}));
  EXPECT_FALSE(r.mark_inside);
  // Ties go to the lower index.
  const std::vector<PooledValue> flat(5, PooledValue{1.0, 0, 0, 0.1});
  EXPECT_EQ(BestInGroup("k1", {0, 1, 2, 3, 4}, x, flat, std::nullopt).best, 0);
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
