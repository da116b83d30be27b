// ReduceToPeriod must give fmod's bits exactly (base/periodic.h): every heading the
// engine and the teams wrap goes through it, so a single differing bit would change
// games.
#include "base/periodic.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "engine/vec2.h"

namespace pitchlab {
namespace {

double ReferenceReduce(double x, double period) {
  double r = std::fmod(x, period);
  if (r < 0.0) r += period;
  return r;
}

void ExpectSameBits(double x, double period) {
  const double got = ReduceToPeriod(x, period);
  const double want = ReferenceReduce(x, period);
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << "x = " << x;
    return;
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
      << "x = " << x << " period = " << period << ": " << got << " vs " << want;
}

TEST(ReduceToPeriod, GivesFmodsBitsAtTheEdgesOfEveryFastPath) {
  for (const double period : {2.0 * kPi, 360.0}) {
    std::vector<double> edges;
    for (const double k : {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0}) {
      const double e = k * period;
      edges.push_back(e);
      edges.push_back(std::nextafter(e, -1e300));
      edges.push_back(std::nextafter(e, 1e300));
    }
    edges.push_back(-0.0);
    edges.push_back(std::numeric_limits<double>::denorm_min());
    edges.push_back(-std::numeric_limits<double>::denorm_min());
    edges.push_back(1e300);
    edges.push_back(-1e300);
    edges.push_back(std::numeric_limits<double>::infinity());
    edges.push_back(-std::numeric_limits<double>::infinity());
    edges.push_back(std::numeric_limits<double>::quiet_NaN());
    for (const double x : edges) ExpectSameBits(x, period);
  }
}

TEST(ReduceToPeriod, GivesFmodsBitsOnRandomArguments) {
  std::mt19937_64 rng(7);
  for (const double period : {2.0 * kPi, 360.0}) {
    for (const double scale : {1.0, 2.5, 10.0, 1e6}) {
      std::uniform_real_distribution<double> u(-scale * period, scale * period);
      for (int i = 0; i < 200000; ++i) ExpectSameBits(u(rng), period);
    }
  }
}

TEST(ReduceToPeriod, WrapAngleAndWrapDegreesStayInTheirRanges) {
  for (const double a : {-7.0, -kPi, 0.0, kPi, 3.5 * kPi, 100.0}) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-12);
  }
  for (const double d : {-540.0, -180.0, -1.0, 0.0, 180.0, 359.0, 725.0}) {
    const double w = WrapDegrees(d);
    EXPECT_GE(w, -180.0);
    EXPECT_LT(w, 180.0);
    EXPECT_NEAR(std::remainder(w - d, 360.0), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace pitchlab
