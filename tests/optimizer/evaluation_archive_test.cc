#include "optimizer/evaluation_archive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "base/rng.h"
#include "optimizer/racing.h"

namespace pitchlab {
namespace {

// Mean and standard error of raw observations, computed directly.
void RawStats(const std::vector<double>& v, double* mean, double* se) {
  const double n = static_cast<double>(v.size());
  *mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0.0;
  for (double x : v) ss += (x - *mean) * (x - *mean);
  *se = std::sqrt(ss / (n - 1.0) / n);
}

TEST(RunningStats, PoolingGroupsEqualsTheRawObservations) {
  Rng rng(7);
  std::vector<double> all;
  RunningStats pooled;
  for (int group : {1, 5, 10, 14, 2}) {
    std::vector<double> g;
    for (int i = 0; i < group; ++i) g.push_back(3.0 + 2.0 * rng.Gaussian());
    all.insert(all.end(), g.begin(), g.end());
    Evaluation e;
    e.samples = group;
    if (group == 1) {
      e.value = g[0];  // a single sample carries no spread
    } else {
      RawStats(g, &e.value, &e.std_error);
    }
    pooled.Add(e);
  }
  double mean, se;
  RawStats(all, &mean, &se);
  EXPECT_EQ(pooled.evaluations, 5);
  EXPECT_EQ(pooled.samples, 32);
  EXPECT_NEAR(pooled.mean, mean, 1e-12);
  EXPECT_NEAR(pooled.StdError(), se, 1e-12);
}

TEST(RunningStats, StandardErrorBeforeThereIsSpread) {
  RunningStats s;
  EXPECT_TRUE(std::isinf(s.StdError()));
  s.Add({1.0, 0.0, 1});
  EXPECT_TRUE(std::isinf(s.StdError()));  // one sample, no estimate
  RunningStats t;
  t.Add({1.0, 0.25, 40});
  EXPECT_DOUBLE_EQ(t.StdError(), 0.25);  // the caller's estimate
  RunningStats u;
  u.Add({2.0, 0.0, 1});
  u.Add({2.0, 0.0, 1});
  EXPECT_EQ(u.StdError(), 0.0);  // deterministic repeats
  u.Add({5.0, 0.0, 1});
  EXPECT_DOUBLE_EQ(u.mean, 3.0);
  EXPECT_NEAR(u.StdError(), std::sqrt(3.0 / 3.0), 1e-15);  // s^2 = 3, n = 3
}

TEST(RunningStats, InvalidEvaluationsThrow) {
  RunningStats s;
  EXPECT_THROW(s.Add({NAN, 0.0, 1}), std::invalid_argument);
  EXPECT_THROW(s.Add({1.0, -0.1, 1}), std::invalid_argument);
  EXPECT_THROW(s.Add({1.0, 0.0, 0}), std::invalid_argument);
  EXPECT_EQ(s.evaluations, 0);
}

TEST(EvaluationArchive, RanksByPooledMeanNotByLuckiestSample) {
  EvaluationArchive a;
  const auto lucky = a.Register({0.1});
  const auto steady = a.Register({0.2});
  const auto unseen = a.Register({0.3});
  a.Add(lucky, {-10.0, 0.0, 1});
  a.Add(lucky, {4.0, 0.0, 1});  // re-evaluated: mean -3
  a.Add(steady, {-4.0, 0.0, 1});
  a.Add(steady, {-4.5, 0.0, 1});  // mean -4.25
  EXPECT_EQ(a.BestByMean(2), steady);
  EXPECT_EQ(a.TopByMean(5, 1), (std::vector<std::int64_t>{steady, lucky}));
  EXPECT_EQ(a.Find({0.3}), unseen);
  EXPECT_FALSE(a.Find({0.4}).has_value());
  EXPECT_FALSE(a.BestByMean(3).has_value());
  EXPECT_THROW(a.Add(99, {1.0, 0.0, 1}), std::invalid_argument);
}

TEST(EvaluationArchive, TiesPreferMoreSamplesThenLowerId) {
  EvaluationArchive a;
  const auto x = a.Register({0.1});
  const auto y = a.Register({0.2});
  const auto z = a.Register({0.3});
  a.Add(x, {1.0, 0.0, 1});
  a.Add(y, {1.0, 0.1, 10});
  a.Add(z, {1.0, 0.0, 1});
  EXPECT_EQ(a.TopByMean(3, 1), (std::vector<std::int64_t>{y, x, z}));
}

TEST(Racing, ClearlyWorseUsesTheNormalApproximation) {
  RunningStats good, bad;
  good.Add({0.0, 0.3, 100});
  bad.Add({1.0, 0.4, 100});
  // Difference 1.0, combined standard error 0.5: z = 2 is the boundary.
  EXPECT_TRUE(ClearlyWorse(bad, good, 1.99));
  EXPECT_FALSE(ClearlyWorse(bad, good, 2.01));
  EXPECT_FALSE(ClearlyWorse(good, bad, 0.0));
  RunningStats single;
  single.Add({100.0, 0.0, 1});  // no spread known: never dropped
  EXPECT_FALSE(ClearlyWorse(single, good, 0.0));
  EXPECT_THROW(ClearlyWorse(bad, good, -1.0), std::invalid_argument);
}

TEST(Racing, SurvivorsAreThoseNotClearlyWorseThanTheLeader) {
  EvaluationArchive a;
  std::vector<std::int64_t> ids;
  for (double mean : {0.0, 0.5, 3.0, -0.2}) {
    ids.push_back(a.Register({mean}));
    a.Add(ids.back(), {mean, 0.5, 50});
  }
  ids.push_back(a.Register({9.0}));  // not evaluated yet: survives
  // Leader -0.2; standard error of a difference 0.707; at z = 2 the bar is 1.414.
  EXPECT_EQ(RaceSurvivors(a, ids, 2.0),
            (std::vector<std::int64_t>{ids[0], ids[1], ids[3], ids[4]}));
}

}  // namespace
}  // namespace pitchlab
