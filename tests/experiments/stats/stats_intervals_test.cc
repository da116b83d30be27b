#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/rng.h"
#include "experiments/stats/distributions.h"
#include "experiments/stats/intervals.h"

namespace pitchlab::stats {
namespace {

TEST(SummarizeMean, UsesTheStudentQuantile) {
  // 1..10: mean 5.5, s = sqrt(55 / 6) = 3.0277; t_{0.975, 9} = 2.262 (NIST/SEMATECH
  // e-Handbook 1.3.6.7.2), so the half-width is 2.262 * 3.0277 / sqrt(10) = 2.166.
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const MeanSummary m = SummarizeMean(v, "goal_diff");
  EXPECT_EQ(m.n, 10);
  EXPECT_DOUBLE_EQ(m.mean, 5.5);
  EXPECT_NEAR(m.stddev, std::sqrt(55.0 / 6.0), 1e-14);
  EXPECT_NEAR(m.standard_error, std::sqrt(55.0 / 6.0) / std::sqrt(10.0), 1e-14);
  EXPECT_NEAR(m.ci95.hi - m.mean, 2.262 * m.standard_error, 0.0005 * m.standard_error);
  EXPECT_NEAR(m.ci95.hi - m.mean, m.mean - m.ci95.lo, 1e-12);
}

TEST(SummarizeMean, SmallSamplesAreWiderThanTheNormalInterval) {
  // Two values 0 and 2: mean 1, s = sqrt 2, se = 1, t_{0.975, 1} = 12.706 (NIST).
  const std::vector<double> v = {0.0, 2.0};
  const MeanSummary m = SummarizeMean(v);
  EXPECT_NEAR(m.ci95.hi, 1.0 + 12.706, 0.001);
  EXPECT_NEAR(m.ci95.lo, 1.0 - 12.706, 0.001);
}

TEST(SummarizeMean, CoversTheTrueMeanAboutNinetyFivePercentOfTheTime) {
  // 2000 samples of 8 normal draws (true mean 0.3): the t interval must cover ~95%
  // (binomial sd 0.5%); the normal interval would cover only ~91% (P(|T_7| < 1.96)).
  Rng rng(20240611);
  int covered = 0;
  constexpr int kTrials = 2000;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<double> v(8);
    for (double& x : v) x = 0.3 + 1.7 * rng.Gaussian();
    const MeanSummary m = SummarizeMean(v);
    if (m.ci95.lo <= 0.3 && 0.3 <= m.ci95.hi) ++covered;
  }
  EXPECT_NEAR(covered / static_cast<double>(kTrials), 0.95, 0.015);
}

TEST(SummarizeMean, OneValueHasAnUnboundedInterval) {
  const std::vector<double> v = {3.0};
  const MeanSummary m = SummarizeMean(v);
  EXPECT_EQ(m.mean, 3.0);
  EXPECT_EQ(m.stddev, 0.0);
  EXPECT_EQ(m.ci95.lo, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.ci95.hi, std::numeric_limits<double>::infinity());
}

TEST(SummarizeMean, ConstantValuesHaveAZeroWidthInterval) {
  const std::vector<double> v = {-1.0, -1.0, -1.0};
  const MeanSummary m = SummarizeMean(v);
  EXPECT_EQ(m.ci95.lo, -1.0);
  EXPECT_EQ(m.ci95.hi, -1.0);
}

TEST(SummarizeMean, RejectsEmptyAndNonFiniteInput) {
  try {
    SummarizeMean(std::vector<double>{}, "goal_diff");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal_diff is empty"), std::string::npos);
  }
  try {
    SummarizeMean(std::vector<double>{1.0, std::nan("")}, "goal_diff");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal_diff[1]"), std::string::npos);
  }
}

}  // namespace
}  // namespace pitchlab::stats
