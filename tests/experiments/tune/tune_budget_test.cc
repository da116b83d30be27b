// The smallest meaningful tuning budget (experiments/tune/tune_def.h, TuneBudgetFloor):
// one rule, computed once, stated in the error; a budget of exactly the minimum runs and
// one game less is refused with the same number.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "experiments/tune/tune.h"
#include "experiments/tune/tune_def.h"
#include "tests/experiments/tune/tune_test_def.h"

namespace pitchlab {
namespace {

// Two principle parameters against simurosot_default, 12 s games.
testing::TestTune Def(const std::string& algorithm, int population, std::int64_t pairs) {
  testing::TestTune d;
  d.strategy = "principle";
  d.tune = {{"k1", {}, {}}, {"swap_margin", {}, {}}};
  d.opponents = {{"simurosot_default", 1.0}};
  d.algorithm = algorithm;
  d.population = population;
  d.pairs_per_candidate = pairs;
  d.seed = 3;
  d.match.half_duration = 6.0;
  d.threads = 2;
  d.progress = false;
  d.validation_pairs = 0;
  return d;
}

// The message of ValidateTuneDef's refusal ("" when it passes).
std::string Refusal(const testing::TestTune& d) {
  try {
    ValidateTuneDef(d, d.Run());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The minimum the error states for a budget of 1 (the number after "budget, ").
std::int64_t StatedMinimum(testing::TestTune d) {
  d.budget_games = 1;
  const std::string m = Refusal(d);
  const std::string key = "smallest meaningful budget, ";
  const auto at = m.find(key);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no minimum stated: " << m;
    return -1;
  }
  return std::stoll(m.substr(at + key.size()));
}

TEST(TuneBudgetTest, TheRule) {
  // S candidates x C games + 2 re-evaluations x R games, per generation.
  TuneBudgetFloor f = MinimumTuneBudget(6, 4, 4, 1);  // C = R = 8
  EXPECT_EQ(f.candidate_games, 8);
  EXPECT_EQ(f.reeval_games, 8);
  EXPECT_EQ(f.generations, 1);
  EXPECT_EQ(f.minimum, 6 * 8 + 2 * 8);
  f = MinimumTuneBudget(3, 2, 1, 3);  // C = 12, R = 6
  EXPECT_EQ(f.minimum, 3 * 12 + 2 * 6);
  // One candidate at a time: two generations, so two candidates are compared.
  f = MinimumTuneBudget(1, 2, 2, 2);  // C = R = 8
  EXPECT_EQ(f.generations, 2);
  EXPECT_EQ(f.minimum, 2 * (8 + 2 * 8));
  EXPECT_NE(f.Explain().find("48 = 2 generations x (1 candidate x 8 games + 2 "
                             "re-evaluations x 8 games)"),
            std::string::npos)
      << f.Explain();
}

TEST(TuneBudgetTest, TheMinimumIsTheRuleForEveryAlgorithmAndNeverMoves) {
  struct Case {
    std::string algorithm;
    int population;
    std::int64_t pairs, opponents, reeval_pairs;
    std::map<std::string, std::string> options;
    std::int64_t step;  // the candidates of one step
  };
  const Case cases[] = {
      {"cmaes", 0, 4, 1, 0, {}, 6},  // lambda = 4 + floor(3 ln 2) = 6
      {"cmaes", 4, 2, 2, 0, {}, 4},  // the population
      {"cmaes", 4, 2, 1, 1, {{"popsize_factor", "2"}}, 8},
      {"spsa", 0, 3, 1, 0, {}, 2},     // theta + c, theta - c
      {"random", 0, 1, 2, 0, {}, 10},  // its default batch
      {"random", 3, 2, 1, 5, {}, 3},
      {"grid", 0, 1, 1, 0, {{"points", "2"}}, 4},  // the whole 2 x 2 grid
      {"nlopt_ln_bobyqa", 0, 2, 1, 0, {}, 1},      // one at a time
  };
  for (const Case& c : cases) {
    testing::TestTune d = Def(c.algorithm, c.population, c.pairs);
    d.opponents.assign(static_cast<std::size_t>(c.opponents), {"simurosot_default", 1});
    if (c.opponents > 1) d.opponents[1] = {"chaser", 1.0};
    d.reeval_pairs = c.reeval_pairs;
    d.algorithm_options = c.options;
    const std::int64_t reeval = c.reeval_pairs > 0 ? c.reeval_pairs : c.pairs;
    const TuneBudgetFloor rule = MinimumTuneBudget(c.step, c.pairs, reeval, c.opponents);
    const std::int64_t minimum = StatedMinimum(d);
    SCOPED_TRACE(c.algorithm + " population " + std::to_string(c.population));
    EXPECT_EQ(minimum, rule.minimum);
    // The same number for every budget below it (it does not move), and the minimum
    // itself passes.
    for (const std::int64_t below : {std::int64_t{2}, minimum / 2, minimum - 1}) {
      d.budget_games = below;
      const std::string m = Refusal(d);
      EXPECT_NE(m.find("smallest meaningful budget, " + std::to_string(minimum) + ":"),
                std::string::npos)
          << m;
      EXPECT_NE(m.find(rule.Explain()), std::string::npos) << m;
    }
    d.budget_games = minimum;
    EXPECT_EQ(Refusal(d), "");
  }
}

// Exactly the minimum runs (one generation, or two one at a time); one game less is
// refused with that number.
TEST(TuneBudgetTest, ExactlyTheMinimumRuns) {
  for (const std::string algorithm : {"cmaes", "nlopt_ln_sbplx"}) {
    testing::TestTune d = Def(algorithm, 3, 1);
    const std::int64_t minimum = StatedMinimum(d);
    ASSERT_GT(minimum, 0);
    d.budget_games = minimum - 1;
    EXPECT_NE(Refusal(d).find("budget, " + std::to_string(minimum) + ":"),
              std::string::npos);
    EXPECT_THROW(RunTune(d), std::invalid_argument);
    d.budget_games = minimum;
    const TuneResult r = RunTune(d);
    EXPECT_GE(r.summary["search"]["generations"].get<std::int64_t>(),
              algorithm == "cmaes" ? 1 : 2)
        << algorithm;
    EXPECT_LE(r.summary["search"]["games"].get<std::int64_t>(), minimum);
  }
}

}  // namespace
}  // namespace pitchlab
