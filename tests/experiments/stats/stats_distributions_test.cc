#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "experiments/stats/distributions.h"

namespace pitchlab::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Coverage of +-k sigma, P(|Z| < k): Wikipedia, "68-95-99.7 rule", table of
// percentage within the range (15 significant digits).
TEST(NormalCdf, MatchesPublishedCoverageOfKSigma) {
  const double coverage[] = {0.682689492137086, 0.954499736103642, 0.997300203936740,
                             0.999936657516334, 0.999999426696856};
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(NormalCdf(k) - NormalCdf(-k), coverage[k - 1], 2e-15) << "k = " << k;
  }
}

TEST(NormalCdf, KeepsRelativePrecisionInTheFarTail) {
  // 2 * Phi(-5) = 1 - 0.999999426696856 (same table) = 5.73303144e-7.
  EXPECT_NEAR(2.0 * NormalCdf(-5.0) / 5.73303144e-7, 1.0, 1e-8);
  // 0.5 * (1 + erf) would return exactly 0 here; erfc keeps the tail.
  EXPECT_GT(NormalCdf(-30.0), 0.0);
  EXPECT_LT(NormalCdf(-30.0), 1e-190);
  EXPECT_EQ(NormalCdf(-kInf), 0.0);
  EXPECT_EQ(NormalCdf(kInf), 1.0);
  EXPECT_EQ(NormalCdf(0.0), 0.5);
  EXPECT_THROW(NormalCdf(std::nan("")), std::invalid_argument);
}

// Two-sided critical values z with P(|Z| < z) = coverage: Wikipedia, "Normal
// distribution", table of z_p for confidence levels (12 decimals).
TEST(NormalQuantile, MatchesPublishedCriticalValues) {
  struct Row {
    double coverage;
    double z;
  };
  const Row rows[] = {{0.80, 1.281551565545},   {0.90, 1.644853626951},
                      {0.95, 1.959963984540},   {0.98, 2.326347874041},
                      {0.99, 2.575829303549},   {0.995, 2.807033768344},
                      {0.998, 3.090232306168},  {0.999, 3.290526731492},
                      {0.9999, 3.890591886413}, {0.99999, 4.417173413469}};
  for (const Row& r : rows) {
    const double p = 0.5 + 0.5 * r.coverage;
    // The table rounds to 5e-13; rounding p itself (its tail 1 - p holds fewer
    // digits) adds up to ~1.5e-12 at the 0.99999 row.
    EXPECT_NEAR(NormalQuantile(p), r.z, 2e-12) << "coverage " << r.coverage;
    EXPECT_NEAR(NormalQuantile(1.0 - p), -r.z, 2e-12) << "coverage " << r.coverage;
  }
}

TEST(NormalQuantile, InvertsTheCdfToRoundingAcrossTheRange) {
  for (double x = -37.0; x <= 8.0; x += 0.37) {
    const double p = NormalCdf(x);
    // How well p pins x down: below 0, p keeps full relative precision; above, p holds
    // 1 - Phi(x) only to an absolute 1.1e-16, i.e. x to 1.1e-16 / density(x).
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
    const double tolerance =
        x < 0.0 ? 1e-13 * std::max(1.0, std::fabs(x)) : 1e-13 + 2.3e-16 / density;
    EXPECT_NEAR(NormalQuantile(p), x, tolerance) << "x = " << x;
  }
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
  EXPECT_EQ(NormalQuantile(0.0), -kInf);
  EXPECT_EQ(NormalQuantile(1.0), kInf);
}

TEST(NormalQuantile, RejectsProbabilitiesOutsideTheUnitInterval) {
  EXPECT_THROW(NormalQuantile(-0.1), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(1.5), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(std::nan("")), std::invalid_argument);
}

// Closed forms of the regularized incomplete beta function.
TEST(RegularizedIncompleteBeta, MatchesClosedForms) {
  for (double x : {0.01, 0.2, 0.5, 0.77, 0.99}) {
    EXPECT_NEAR(RegularizedIncompleteBeta(3.5, 1.0, x), std::pow(x, 3.5), 1e-14);
    EXPECT_NEAR(RegularizedIncompleteBeta(1.0, 4.0, x), 1.0 - std::pow(1.0 - x, 4.0),
                1e-14);
    // I_x(1/2, 1/2) = (2 / pi) asin(sqrt x) (the arcsine distribution).
    EXPECT_NEAR(RegularizedIncompleteBeta(0.5, 0.5, x),
                2.0 / std::numbers::pi * std::asin(std::sqrt(x)), 1e-14);
  }
  EXPECT_NEAR(RegularizedIncompleteBeta(40.0, 40.0, 0.5), 0.5, 1e-13);
  EXPECT_EQ(RegularizedIncompleteBeta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(RegularizedIncompleteBeta(2.0, 3.0, 1.0), 1.0);
  EXPECT_THROW(RegularizedIncompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(1.0, 1.0, 1.5), std::invalid_argument);
}

// Upper critical values t_{dof, a} with P(T > t) = a: NIST/SEMATECH e-Handbook of
// Statistical Methods, section 1.3.6.7.2, "Critical values of the Student's t
// distribution" (3 decimals).
TEST(StudentTQuantile, MatchesNistTable) {
  struct Row {
    double dof;
    double upper_tail;
    double t;
  };
  const Row rows[] = {{1, 0.10, 3.078},   {1, 0.025, 12.706},  {2, 0.025, 4.303},
                      {3, 0.025, 3.182},  {5, 0.025, 2.571},   {5, 0.001, 5.893},
                      {9, 0.025, 2.262},  {10, 0.025, 2.228},  {10, 0.005, 3.169},
                      {20, 0.05, 1.725},  {29, 0.025, 2.045},  {30, 0.025, 2.042},
                      {60, 0.025, 2.000}, {100, 0.025, 1.984}, {100, 0.001, 3.174}};
  for (const Row& r : rows) {
    EXPECT_NEAR(StudentTQuantile(1.0 - r.upper_tail, r.dof), r.t, 5.1e-4)
        << "dof " << r.dof << ", tail " << r.upper_tail;
    EXPECT_NEAR(StudentTQuantile(r.upper_tail, r.dof), -r.t, 5.1e-4);
  }
}

TEST(StudentTQuantile, InvertsTheCdf) {
  for (double dof : {1.0, 2.0, 3.0, 4.5, 7.0, 29.0, 250.0, 1e6}) {
    for (double p : {1e-6, 0.01, 0.2, 0.5, 0.8, 0.975, 0.999999}) {
      const double t = StudentTQuantile(p, dof);
      EXPECT_NEAR(StudentTCdf(t, dof), p, 5e-12) << "dof " << dof << ", p " << p;
    }
  }
}

TEST(StudentTQuantile, ClosedFormsAgreeWithTheGeneralPath) {
  // dof 1 and 2 have closed forms; dof slightly off them takes the bisection path.
  EXPECT_NEAR(StudentTQuantile(0.975, 1.0), StudentTQuantile(0.975, 1.0 + 1e-9), 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 2.0), StudentTQuantile(0.975, 2.0 + 1e-9), 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 1.0), std::tan(0.475 * std::numbers::pi), 1e-12);
}

TEST(StudentTQuantile, ApproachesTheNormalForLargeDof) {
  // Cornish-Fisher (Abramowitz & Stegun 26.7.5): t_p = z + g1 / dof + g2 / dof^2 +
  // O(dof^-3), g1 = (z^3 + z) / 4, g2 = (5 z^5 + 16 z^3 + 3 z) / 96.
  const double z = NormalQuantile(0.975);
  const double g1 = (std::pow(z, 3) + z) / 4.0;
  const double g2 = (5.0 * std::pow(z, 5) + 16.0 * std::pow(z, 3) + 3.0 * z) / 96.0;
  for (double dof : {1e3, 1e4, 1e6, 1e8}) {
    const double expansion = z + g1 / dof + g2 / (dof * dof);
    EXPECT_NEAR(StudentTQuantile(0.975, dof), expansion, 5.0 / (dof * dof * dof) + 3e-9)
        << "dof " << dof;
  }
  // And is always wider than the normal for finite dof.
  for (double dof : {1.0, 5.0, 30.0, 1000.0}) {
    EXPECT_GT(StudentTQuantile(0.975, dof), NormalQuantile(0.975));
  }
}

TEST(StudentT, RejectsBadArguments) {
  EXPECT_THROW(StudentTQuantile(0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(1.0, 5.0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.9, 0.0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.9, -3.0), std::invalid_argument);
  EXPECT_THROW(StudentTCdf(1.0, kInf), std::invalid_argument);
  EXPECT_THROW(StudentTCdf(std::nan(""), 3.0), std::invalid_argument);
  EXPECT_EQ(StudentTCdf(kInf, 3.0), 1.0);
  EXPECT_EQ(StudentTCdf(-kInf, 3.0), 0.0);
  EXPECT_EQ(StudentTCdf(0.0, 3.0), 0.5);
}

}  // namespace
}  // namespace pitchlab::stats
