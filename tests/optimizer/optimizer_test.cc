// The ask/tell contract every algorithm shares, the registry, and determinism.
#include "optimizer/optimizer.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/optimizer/synthetic.h"

namespace pitchlab {
namespace {

using testing::LoopSettings;
using testing::RunLoop;

OptimizerOptions Options(int d, std::int64_t budget, std::uint64_t seed = 1) {
  OptimizerOptions o;
  o.dimension = d;
  o.budget = budget;
  o.seed = seed;
  return o;
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, ListsEveryAlgorithmSorted) {
  EXPECT_EQ(OptimizerNames(),
            (std::vector<std::string>{
                "cmaes", "grid", "nlopt_gn_crs2_lm", "nlopt_gn_direct_l", "nlopt_gn_esch",
                "nlopt_gn_isres", "nlopt_gn_mlsl", "nlopt_ln_bobyqa", "nlopt_ln_cobyla",
                "nlopt_ln_neldermead", "nlopt_ln_sbplx", "random", "spsa"}));
  for (const auto& name : OptimizerNames()) {
    EXPECT_EQ(MakeOptimizer(name, Options(2, 50))->Name(), name);
  }
}

TEST(Registry, UnknownNameListsEveryAllowedName) {
  const std::string msg = MessageOf([] { MakeOptimizer("LN_BOBYQA", Options(2, 10)); });
  EXPECT_NE(msg.find("unknown optimizer 'LN_BOBYQA'"), std::string::npos) << msg;
  for (const auto& name : OptimizerNames()) {
    EXPECT_NE(msg.find(name), std::string::npos) << name << " missing from: " << msg;
  }
  EXPECT_THROW(MakeOptimizer("", Options(2, 10)), std::invalid_argument);
}

TEST(Registry, InvalidCommonOptionsNameTheField) {
  auto make = [](OptimizerOptions o) { return [o] { MakeOptimizer("random", o); }; };
  OptimizerOptions o = Options(0, 10);
  EXPECT_NE(MessageOf(make(o)).find("dimension"), std::string::npos);
  o = Options(2, 0);
  EXPECT_NE(MessageOf(make(o)).find("budget"), std::string::npos);
  o = Options(2, 10);
  o.initial = {0.5};
  EXPECT_NE(MessageOf(make(o)).find("initial"), std::string::npos);
  o.initial = {0.5, 1.5};
  EXPECT_NE(MessageOf(make(o)).find("[0, 1]"), std::string::npos);
  o = Options(2, 10);
  o.step = 0.0;
  EXPECT_NE(MessageOf(make(o)).find("step"), std::string::npos);
  o = Options(2, 10);
  o.population = -1;
  EXPECT_NE(MessageOf(make(o)).find("population"), std::string::npos);
}

TEST(Registry, UnknownAlgorithmOptionListsTheKnownOnes) {
  OptimizerOptions o = Options(2, 100);
  o.algorithm_options = {{"restart", "ipop"}};  // typo of "restarts"
  const std::string msg = MessageOf([&] { MakeOptimizer("cmaes", o); });
  EXPECT_NE(msg.find("unknown option(s) restart"), std::string::npos) << msg;
  EXPECT_NE(msg.find("restarts"), std::string::npos) << msg;
  o.algorithm_options = {{"restarts", "sometimes"}};
  EXPECT_NE(MessageOf([&] { MakeOptimizer("cmaes", o); }).find("none, ipop, bipop"),
            std::string::npos);
  o.algorithm_options = {{"points", "x"}};
  EXPECT_THROW(MakeOptimizer("grid", o), std::invalid_argument);
  o.algorithm_options = {{"local", "nlopt_gn_direct_l"}};
  EXPECT_NE(MessageOf([&] { MakeOptimizer("nlopt_gn_mlsl", o); }).find("nlopt_ln_bobyqa"),
            std::string::npos);
}

TEST(AskTell, BatchMustBeToldBeforeTheNextAsk) {
  OptimizerOptions o = Options(3, 100);
  o.population = 4;
  auto opt = MakeOptimizer("random", o);
  const auto batch = opt->Ask();
  ASSERT_EQ(batch.size(), 4u);
  EXPECT_THROW(opt->Ask(), std::logic_error);
  // Partial tells are fine; the batch completes with the last one.
  opt->Tell({batch[0], batch[1]}, {{1.0, 0.0, 1}, {2.0, 0.0, 1}});
  EXPECT_THROW(opt->Ask(), std::logic_error);
  EXPECT_FALSE(opt->Done());
  opt->Tell({batch[2], batch[3]}, {{3.0, 0.0, 1}, {0.5, 0.0, 1}});
  EXPECT_EQ(opt->Ask().size(), 4u);
}

TEST(AskTell, BadTellsChangeNothing) {
  OptimizerOptions o = Options(2, 100);
  o.population = 2;
  auto opt = MakeOptimizer("random", o);
  auto batch = opt->Ask();
  EXPECT_THROW(opt->Tell(batch, {{1.0, 0.0, 1}}), std::invalid_argument);
  Candidate forged = batch[0];
  forged.x[0] += 0.01;
  EXPECT_THROW(opt->Tell({forged}, {{1.0, 0.0, 1}}), std::invalid_argument);
  Candidate unknown = batch[0];
  unknown.id = 1000;
  EXPECT_THROW(opt->Tell({unknown}, {{1.0, 0.0, 1}}), std::invalid_argument);
  // One bad evaluation in the call: the good one before it is not recorded either.
  EXPECT_THROW(opt->Tell(batch, {{1.0, 0.0, 1}, {NAN, 0.0, 1}}), std::invalid_argument);
  EXPECT_EQ(opt->archive().Get(batch[0].id).stats.evaluations, 0);
  opt->Tell(batch, {{1.0, 0.0, 1}, {2.0, 0.0, 1}});
  EXPECT_EQ(opt->archive().Get(batch[0].id).stats.evaluations, 1);
}

TEST(AskTell, BudgetIsSpentExactlyEvenWhenBatchesDoNotDivideIt) {
  OptimizerOptions o = Options(2, 23);
  o.population = 5;
  auto opt = MakeOptimizer("random", o);
  const auto r = RunLoop(*opt, testing::Sphere({0.2, 0.7}));
  EXPECT_EQ(r.asked, 23);
  EXPECT_TRUE(opt->Done());
  EXPECT_TRUE(opt->Ask().empty());
}

TEST(AskTell, RecommendationIsTheBestReevaluatedMeanNotTheLuckiestSample) {
  OptimizerOptions o = Options(1, 3);
  o.population = 3;
  auto opt = MakeOptimizer("random", o);
  auto b = opt->Ask();
  opt->Tell(b, {{-100.0, 0.0, 1}, {0.0, 0.0, 1}, {5.0, 0.0, 1}});
  // Nothing re-evaluated yet: the incumbent (best mean so far) stands in.
  EXPECT_EQ(opt->Recommendation(), b[0].x);
  EXPECT_EQ(opt->Incumbent().id, b[0].id);
  EXPECT_EQ(opt->Leaders(2)[1].id, b[1].id);
  // Re-evaluations: the lucky one regresses to +50, the steady one stays near 0.
  opt->Tell({b[0], b[1], b[1]}, {{200.0, 0.0, 1}, {-1.0, 0.0, 1}, {1.0, 0.0, 1}});
  EXPECT_EQ(opt->Recommendation(), b[1].x);
  EXPECT_EQ(opt->archive().Get(b[1].id).stats.evaluations, 3);
}

// Same seed and same told values => the same candidates, bit for bit; another seed
// changes the stochastic algorithms. Two runs of every algorithm on a noisy sphere.
class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameSeedSameSequence) {
  const std::string name = GetParam();
  auto run = [&](std::uint64_t seed) {
    OptimizerOptions o = Options(3, 120, seed);
    auto opt = MakeOptimizer(name, o);
    LoopSettings s;
    s.noise_sd = 0.1;
    s.noise_seed = 5;
    s.reeval_every = 15;
    return RunLoop(*opt, testing::Sphere({0.3, 0.6, 0.45}), s);
  };
  const auto a = run(11), b = run(11), c = run(12);
  ASSERT_GT(a.trace.size(), 10u);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.recommendation, b.recommendation);
  const bool deterministic_algorithm =
      name == "grid" || name == "nlopt_gn_direct_l" || name.rfind("nlopt_ln_", 0) == 0;
  if (!deterministic_algorithm) {
    EXPECT_NE(a.trace, c.trace);
  }
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Determinism,
                         ::testing::ValuesIn(OptimizerNames()));

// StepCandidates: the candidates one step asks for, whatever the budget (a tuning run
// derives its smallest budget from it before it runs): the first batch of an uncut
// budget has that size, and no budget makes a first batch larger.
TEST(StepCandidates, IsTheFirstBatchOfAnUncutBudgetAndNeverDependsOnTheBudget) {
  for (const auto& name : OptimizerNames()) {
    for (int population : {0, 3}) {
      SCOPED_TRACE(name + " population " + std::to_string(population));
      OptimizerOptions big = Options(2, 1'000'000);
      big.population = population;
      auto opt = MakeOptimizer(name, big);
      const std::int64_t step = opt->StepCandidates();
      EXPECT_GE(step, 1);
      EXPECT_EQ(static_cast<std::int64_t>(opt->Ask().size()), step);
      for (std::int64_t budget : {std::int64_t{1}, std::int64_t{2}, step, step + 1}) {
        OptimizerOptions o = big;
        o.budget = budget;
        auto small = MakeOptimizer(name, o);
        EXPECT_EQ(small->StepCandidates(), step) << "budget " << budget;
        EXPECT_LE(static_cast<std::int64_t>(small->Ask().size()), step)
            << "budget " << budget;
      }
    }
  }
  // The options that set it.
  OptimizerOptions o = Options(2, 1'000'000);
  EXPECT_EQ(MakeOptimizer("cmaes", o)->StepCandidates(), 6);  // 4 + floor(3 ln 2)
  o.algorithm_options = {{"popsize_factor", "2"}};
  EXPECT_EQ(MakeOptimizer("cmaes", o)->StepCandidates(), 12);
  o.algorithm_options = {{"points", "2"}};
  EXPECT_EQ(MakeOptimizer("grid", o)->StepCandidates(), 4);  // the whole 2 x 2 grid
  EXPECT_EQ(MakeOptimizer("spsa", Options(2, 1'000'000))->StepCandidates(), 2);
  EXPECT_EQ(MakeOptimizer("random", Options(2, 1'000'000))->StepCandidates(), 10);
}

}  // namespace
}  // namespace pitchlab
