// A short real tuning run from a deliberately bad start improves significantly on
// fresh seeds.
#include <gtest/gtest.h>

#include <string>

#include "experiments/tune/tune.h"
#include "tests/experiments/tune/tune_test_def.h"

namespace pitchlab {
namespace {

TEST(TuneImproveTest, BadStartImprovesOnFreshSeeds) {
  testing::TestTune d;
  d.strategy = "principle";
  d.tune = {{"k1", {}, {}}, {"max_speed", {}, {}}, {"kick_speed", {}, {}}};
  // k1 = 0.05 (fitness almost only by goal distance), slow robots, soft kicks: about
  // -0.6 goals per 30 s game against simurosot_default where the defaults score +0.5.
  d.start = {{"k1", "0.05"}, {"max_speed", "0.2"}, {"kick_speed", "0.3"}};
  d.opponents = {{"simurosot_default", 1.0}};
  d.objective = "goal_diff";
  d.algorithm = "cmaes";
  d.population = 6;
  d.pairs_per_candidate = 2;
  d.budget_games = 240;
  d.seed = 3;
  d.match.half_duration = 15.0;
  d.threads = 2;
  d.progress = false;
  d.validation_pairs = 24;
  const TuneResult r = RunTune(d);
  ASSERT_FALSE(r.validation.is_null());
  const auto& diff = r.validation["against"][0]["difference"];
  EXPECT_TRUE(diff["improved"].get<bool>()) << r.validation.dump(2);
  EXPECT_GT(diff["ci95"][0].get<double>(), 0.0);
  EXPECT_GT(r.validation["against"][0]["best"]["value"].get<double>(),
            r.validation["against"][0]["start"]["value"].get<double>());
  EXPECT_NE(r.best_spec, r.start_spec);
  EXPECT_LE(r.summary["search"]["games"].get<std::int64_t>(), d.budget_games);
}

}  // namespace
}  // namespace pitchlab
