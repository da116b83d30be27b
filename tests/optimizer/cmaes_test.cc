#include "optimizer/cmaes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/optimizer/synthetic.h"

namespace pitchlab {
namespace {

using testing::LoopResult;
using testing::LoopSettings;
using testing::RunLoop;

OptimizerOptions Options(int d, std::int64_t budget, std::uint64_t seed,
                         const std::string& restarts) {
  OptimizerOptions o;
  o.dimension = d;
  o.budget = budget;
  o.seed = seed;
  o.algorithm_options.insert_or_assign("restarts", restarts);
  return o;
}

TEST(CmaRun, TutorialDefaultParameters) {
  // n = 10: lambda = 4 + floor(3 ln 10) = 10, mu = 5; n = 2: lambda = 6, mu = 3.
  EXPECT_EQ(DefaultCmaLambda(10), 10);
  EXPECT_EQ(DefaultCmaLambda(2), 6);
  EXPECT_EQ(DefaultCmaLambda(1), 4);
  CmaRun run(Eigen::VectorXd::Constant(10, 0.5), 0.3, {});
  EXPECT_EQ(run.lambda(), 10);
  EXPECT_EQ(run.mu(), 5);
  EXPECT_THROW(CmaRun(Eigen::VectorXd(0), 0.3, {}), std::invalid_argument);
  EXPECT_THROW(CmaRun(Eigen::VectorXd::Zero(2), 0.0, {}), std::invalid_argument);
}

TEST(Cmaes, ReflectionFoldsEveryPointIntoTheBox) {
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(0.3), 0.3);
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(1.25), 0.75);
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(-0.25), 0.25);
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(2.5), 0.5);
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(-1.75), 0.25);
  EXPECT_DOUBLE_EQ(ReflectIntoUnit(1.0), 1.0);
}

// Noiseless 10-D sphere sum x_i^2 on [-5, 5]^10, start uniformly random, sigma0 = 0.3
// of the range (3 in real units), lambda = 10: evaluations until a candidate has
// f < 1e-8. Published CMA-ES figures put a run on the easiest problems at the low end
// of "100 N to 300 N^2" evaluations (Hansen, c-cmaes documentation); this
// implementation averages about 1,570 (= 157 N) over seeds 1..20 (1,320 to 1,890).
// Asserted: between 100 N = 1,000 and 1.5 x 1,600 = 2,400 on each of three seeds.
TEST(Cmaes, Sphere10DReachesOneEminus8InAboutSixteenHundredEvaluations) {
  for (std::uint64_t seed : {1, 2, 3}) {
    OptimizerOptions o = Options(10, 100000, seed, "none");
    Rng start(seed * 7919);
    o.initial.resize(10);
    for (double& u : o.initial) u = start.Uniform();
    o.step = 0.3;
    CmaesOptimizer opt(o);
    const auto f = testing::Sphere(std::vector<double>(10, 0.5));
    std::int64_t evaluations = 0;
    bool reached = false;
    while (!reached && !opt.Done()) {
      const auto batch = opt.Ask();
      std::vector<Evaluation> evals;
      for (const auto& c : batch) {
        evals.push_back({f(c.x), 0.0, 1});
        ++evaluations;
        reached = reached || evals.back().value < 1e-8;
      }
      opt.Tell(batch, evals);
    }
    ASSERT_TRUE(reached) << "seed " << seed;
    EXPECT_GE(evaluations, 1000) << "seed " << seed;
    EXPECT_LE(evaluations, 2400) << "seed " << seed;
  }
}

// An optimum on the faces of the box (u = 0 and u = 1 in two coordinates): the
// reflection lets the search converge onto the boundary, noiseless, 3-D.
TEST(Cmaes, ConvergesToAnOptimumOnTheBoundary) {
  OptimizerOptions o = Options(3, 3000, 4, "none");
  o.recommend_min_evaluations = 1;  // noiseless: every single value is exact
  CmaesOptimizer opt(o);
  const auto f = testing::Sphere({0.0, 1.0, 0.4});
  const auto r = RunLoop(opt, f);
  EXPECT_LT(f(r.recommendation), 1e-8);
}

// Noisy sphere, 4-D, optimum at (0.3, 0.43, 0.57, 0.7), f(start) = 8.9, noise sd 0.1
// on every evaluation, budget 1,000 (+ 50 incumbent and 60 final re-evaluations):
// the recommendation's true value is below 0.1 (seeds 1..10: 0.006 to 0.064).
TEST(Cmaes, NoisySphere4DWithin0point1In1000Evaluations) {
  OptimizerOptions o = Options(4, 1000, 3, "ipop");
  CmaesOptimizer opt(o);
  const auto f = testing::Sphere({0.3, 0.3 + 0.4 / 3, 0.3 + 0.8 / 3, 0.7});
  LoopSettings s{0.1, 1003, 20, 5, 10};
  const auto r = RunLoop(opt, f, s);
  EXPECT_EQ(r.asked, 1000 - 1000 % 8);  // whole generations of lambda = 8
  EXPECT_LT(f(r.recommendation), 0.1);
}

// Noisy Rosenbrock, 2-D on [-2, 2]^2, f(start) = 1, noise sd 0.01, budget 1,000:
// true value below 0.03 (seeds 1..10: 0.0009 to 0.018).
TEST(Cmaes, NoisyRosenbrock2DWithin0point03In1000Evaluations) {
  OptimizerOptions o = Options(2, 1000, 5, "ipop");
  o.step = 0.1;
  CmaesOptimizer opt(o);
  LoopSettings s{0.01, 1005, 20, 5, 10};
  const auto r = RunLoop(opt, testing::Rosenbrock, s);
  EXPECT_LT(testing::Rosenbrock(r.recommendation), 0.03);
}

// Noise-aware population: popsize_factor multiplies lambda; with noise sd 1 (ten
// times more) on the 4-D sphere, lambda = 32 still gets within 0.5 (f(start) = 8.9).
TEST(Cmaes, LargerPopulationForNoise) {
  OptimizerOptions o = Options(4, 3000, 6, "none");
  o.algorithm_options.insert_or_assign("popsize_factor", std::string("4"));
  CmaesOptimizer opt(o);
  EXPECT_EQ(opt.run().lambda(), 32);
  const auto f = testing::Sphere({0.3, 0.3 + 0.4 / 3, 0.3 + 0.8 / 3, 0.7});
  LoopSettings s{1.0, 1006, 32, 5, 20};
  const auto r = RunLoop(opt, f, s);
  EXPECT_LT(f(r.recommendation), 0.5);
}

// Shifted Rastrigin, 5-D (about 11^5 local minima), noiseless, budget 60,000 per run,
// seeds 1..5: IPOP restarts (population doubling up to 512) solve it (f < 1e-6) in
// most runs, a single run with the default population in none (seeds 1..20: 14/20
// against 0/20; the single runs end in local minima with median f = 5.0).
TEST(Cmaes, IpopBeatsASingleRunOnRastrigin5D) {
  int solved_ipop = 0, solved_single = 0;
  double sum_ipop = 0.0, sum_single = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (const std::string mode : {"ipop", "none"}) {
      OptimizerOptions o = Options(5, 60000, seed, mode);
      o.recommend_min_evaluations = 1;
      CmaesOptimizer opt(o);
      const double f =
          testing::Rastrigin(RunLoop(opt, testing::Rastrigin).recommendation);
      if (mode == "ipop") {
        EXPECT_GT(opt.restarts(), 0);
        solved_ipop += f < 1e-6;
        sum_ipop += f;
      } else {
        EXPECT_EQ(opt.restarts(), 0);
        solved_single += f < 1e-6;
        sum_single += f;
      }
    }
  }
  EXPECT_GE(solved_ipop, 3);
  EXPECT_LT(solved_single, solved_ipop);
  EXPECT_LT(sum_ipop, sum_single);
}

// BIPOP on 2-D Rastrigin, budget 5,000, seeds 1..8: solves more runs than a single
// run (over seeds 1..20: 14/20 against 4/20).
TEST(Cmaes, BipopBeatsASingleRunOnRastrigin2D) {
  int solved_bipop = 0, solved_single = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const std::string mode : {"bipop", "none"}) {
      OptimizerOptions o = Options(2, 5000, seed, mode);
      o.recommend_min_evaluations = 1;
      CmaesOptimizer opt(o);
      const double f =
          testing::Rastrigin(RunLoop(opt, testing::Rastrigin).recommendation);
      (mode == "bipop" ? solved_bipop : solved_single) += f < 1e-6;
    }
  }
  EXPECT_GT(solved_bipop, solved_single);
}

// BIPOP's budget rule (Hansen 2009): max_restarts counts the large-population runs, the
// small-population regime is limited by evaluations. 10-D Rastrigin, budget 200,000,
// seeds 1..11. When max_restarts counted every run, BIPOP stopped after 37-57k
// evaluations and solved 1 of 11; IPOP solved 11 of 11 (median 84k evaluations).
TEST(Cmaes, BipopSpendsItsBudgetOnRastrigin10D) {
  constexpr std::int64_t kBudget = 200000;
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 11; ++seed) {
    OptimizerOptions o = Options(10, kBudget, seed, "bipop");
    o.recommend_min_evaluations = 1;
    CmaesOptimizer opt(o);
    const LoopResult r = RunLoop(opt, testing::Rastrigin);
    const double f = testing::Rastrigin(r.recommendation);
    const bool ok = f < 1e-6;
    solved += ok;
    // Unsolved, it restarts until the budget is spent (up to one population's worth,
    // which may not fit) or the large regime has doubled max_restarts times.
    if (!ok) {
      EXPECT_GT(r.asked, kBudget * 9 / 10) << "seed " << seed << ": f " << f;
    }
  }
  // With the rule: 9 of 11 (the other two end at f = 0.995 after 199,971 and 199,981
  // evaluations).
  EXPECT_GE(solved, 7);
}

TEST(Cmaes, SingleRunStopsByItsCriteria) {
  OptimizerOptions o = Options(2, 100000, 8, "none");
  CmaesOptimizer opt(o);
  const auto r = RunLoop(opt, testing::Sphere({0.25, 0.6}));
  EXPECT_TRUE(opt.Done());
  EXPECT_FALSE(opt.run().stop_reason().empty());
  EXPECT_LT(r.asked, 100000);  // stopped by tolx/tolfun, not by the budget
  EXPECT_LT(r.best_seen, 1e-15);
}

}  // namespace
}  // namespace pitchlab
