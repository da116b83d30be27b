// Sweep point generation: grids and Latin hypercubes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "experiments/kinds/sweep/sweep_points.h"

namespace pitchlab {
namespace {

SweepParam Param(const std::string& name, double min, double max, double step,
                 int count = 0) {
  SweepParam p;
  p.name = name;
  p.min = min;
  p.max = max;
  p.step = step;
  p.count = count;
  return p;
}

TEST(SweepGrid, StepGridEndsOnMaxWithCleanValues) {
  const std::vector<double> v = GridValues(Param("k1", 0.0, 1.0, 0.05));
  ASSERT_EQ(v.size(), 21u);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v[3], 0.15);  // not 0.15000000000000002
  EXPECT_EQ(v.back(), 1.0);
  const std::vector<double> c = GridValues(Param("x", 1.0, 2.0, 0.0, 5));
  EXPECT_EQ(c, (std::vector<double>{1.0, 1.25, 1.5, 1.75, 2.0}));
}

TEST(SweepGrid, IntegerGridRoundsAndDeduplicates) {
  SweepParam p = Param("n", 1, 3, 0.0, 5);
  p.integer = true;
  EXPECT_EQ(GridValues(p), (std::vector<double>{1, 2, 3}));
}

TEST(SweepGrid, TwoDimensionsFirstVariesSlowest) {
  const auto pts = GridPoints({Param("a", 0, 1, 1), Param("b", 0, 2, 1)});
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[0], (std::vector<double>{0, 0}));
  EXPECT_EQ(pts[1], (std::vector<double>{0, 1}));
  EXPECT_EQ(pts[3], (std::vector<double>{1, 0}));
  EXPECT_EQ(pts[5], (std::vector<double>{1, 2}));
}

TEST(SweepLhs, EveryStratumOnceInEachProjection) {
  const std::vector<SweepParam> params = {Param("a", 0, 1, 0), Param("b", -2, 6, 0),
                                          Param("c", 10, 11, 0)};
  const int n = 17;
  const auto pts = LatinHypercube(params, n, 42);
  ASSERT_EQ(pts.size(), static_cast<std::size_t>(n));
  for (std::size_t d = 0; d < params.size(); ++d) {
    std::set<int> strata;
    for (const auto& p : pts) {
      const double u = (p[d] - params[d].min) / (params[d].max - params[d].min);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(static_cast<int>(u * n));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << d;
  }
}

TEST(SweepLhs, DeterministicBySeed) {
  const std::vector<SweepParam> params = {Param("a", 0, 1, 0), Param("b", 0, 1, 0)};
  EXPECT_EQ(LatinHypercube(params, 8, 5), LatinHypercube(params, 8, 5));
  EXPECT_NE(LatinHypercube(params, 8, 5), LatinHypercube(params, 8, 6));
}

TEST(SweepSpec, PointDefSetsTypedValuesOnTheBase) {
  SweepParam k1 = Param("k1", 0, 1, 0.5);
  SweepParam interval = Param("interval", 1, 600, 1);
  interval.integer = true;
  const StrategyDef p = PointDef(ResolveStrategy("principle"), {k1}, {0.25});
  EXPECT_EQ(p.canonical, "principle(k1=0.25)");
  EXPECT_EQ(p.values.GetDouble("k1"), 0.25);
  // Arguments of the base stay; a swept one is replaced; the canonical spec lists them
  // in declaration order and resolves back to the same values.
  const StrategyDef q =
      PointDef(ResolveStrategy("principle(swap_margin=0.1,k1=0.5)"), {k1}, {0.75});
  EXPECT_EQ(q.canonical, "principle(k1=0.75,swap_margin=0.1)");
  EXPECT_EQ(ResolveStrategy(q.canonical).values, q.values);
  const StrategyDef r = PointDef(ResolveStrategy("random"), {interval}, {12});
  EXPECT_EQ(r.canonical, "random(interval=12)");
  EXPECT_EQ(r.values.GetInt("interval"), 12);
  // Out of range: the table says so.
  EXPECT_THROW(PointDef(ResolveStrategy("principle"), {k1}, {1.5}),
               std::invalid_argument);
}

// A point sets strategy parameters on its entrant and match conditions on its own match
// config; a sweep of strategy parameters only leaves the run's config to every point.
TEST(SweepSpec, MatchConditionsGoToThePointsMatchConfig) {
  SweepSection w;
  w.params = {Param("k1", 0, 1, 1), Param("match.camera.latency_ticks", 0, 2, 2)};
  w.params[1].integer = true;
  MatchConfig run;
  run.half_duration = 60.0;
  const std::vector<SweepPoint> points =
      SweepPoints(w, ResolveStrategy("principle"), run, 1);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[1].entrant->spec, "principle(k1=0)");
  ASSERT_NE(points[1].match, nullptr);
  EXPECT_EQ(points[1].match->camera.latency_ticks, 2);
  EXPECT_EQ(points[1].match->half_duration, 60.0);
  EXPECT_EQ(points[2].match->camera.latency_ticks, 0);
  EXPECT_EQ(PointMatch(run, w.params, {1, 1}).camera.latency_ticks, 1);
  w.params.pop_back();
  EXPECT_EQ(SweepPoints(w, ResolveStrategy("principle"), run, 1)[0].match, nullptr);
}

}  // namespace
}  // namespace pitchlab
