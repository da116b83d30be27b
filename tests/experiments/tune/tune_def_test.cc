// A tuning stream's header read back into the run it defines (TuneRunFromJson, tune.h):
// what `pitchlab verify` follows a tuning run's games with. TuneRunJson of what it reads
// is the header again, and a header it cannot read is named by its key.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "experiments/run/stream/stream_reader.h"
#include "experiments/tune/tune.h"
#include "tests/experiments/tune/tune_test_def.h"

namespace pitchlab {
namespace {

using Json = nlohmann::ordered_json;

// The header read back, written again.
Json RoundTrip(const Json& header) {
  const TuneRunDef t = TuneRunFromJson(header, "");
  return pitchlab::TuneRunJson(t.def, t.run);
}

TEST(TuneRunFromJson, TheCommittedTuningRunsHeaderIsReadBackToItself) {
  const std::string source = PITCHLAB_SOURCE_DIR;
  StreamReader reader(source + "/results/tune_principle/games.jsonl.gz");
  ASSERT_TRUE(reader.has_header());
  const Json& run = reader.header().at("run");
  ASSERT_TRUE(run.contains("hall_of_fame"));  // the committed config's kind of header
  const TuneRunDef t = TuneRunFromJson(run, source + "/experiments");
  EXPECT_EQ(pitchlab::TuneRunJson(t.def, t.run).dump(), run.dump());
  EXPECT_EQ(t.def.hall_of_fame, 3);
  EXPECT_EQ(t.run.pairs, 2);
  EXPECT_EQ(t.run.seed, 1u);
  EXPECT_EQ(t.run.out_dir, "");  // nothing written
}

TEST(TuneRunFromJson, EveryPartOfTheDefinitionIsReadBack) {
  // Racing, narrowed bounds and a start of its own, a fixed bool, weights, a hall of
  // fame, re-evaluation pairs, algorithm options, other SPRT bounds and match.
  testing::TestTune t;
  t.strategy = "principle";
  t.tune = {{"k1", 0.2, 0.9}, {"position_gain", {}, {}}};
  t.start = {{"k1", "0.3"}};
  t.fixed = {{"defender_pass", "false"}, {"swap_margin", "0.1"}};
  t.opponents = {{"chaser", 2.0}, {"wall", 0.5}};
  t.hall_of_fame = 2;
  t.hall_of_fame_weight = 0.25;
  t.objective = "elo";
  t.algorithm_options = {{"popsize_factor", "2"}};
  t.population = 6;
  t.step = 0.2;
  t.budget_games = 500;
  t.pairs_per_candidate = 2;
  t.reeval_pairs = 3;
  t.racing = true;
  t.race_round_pairs = 1;
  t.race_z = 1.2;
  t.validation_pairs = 4;
  t.sprt_elo0 = -5.0;
  t.sprt_elo1 = 15.0;
  t.sprt_alpha = 0.1;
  t.sprt_beta = 0.2;
  t.seed = 77;
  t.match.half_duration = 1.5;
  const Json header = testing::TuneRunJson(t);
  EXPECT_EQ(RoundTrip(header).dump(), header.dump());
  // An integer parameter, every tunable one, no validation, another algorithm.
  testing::TestTune r;
  r.strategy = "random";
  r.tune = {{"interval", 10.0, 13.0}};
  r.start = {{"interval", "12"}};
  r.opponents = {{"idle", 1.0}};
  r.algorithm = "random";
  r.validation_pairs = 0;
  const Json random = testing::TuneRunJson(r);
  EXPECT_EQ(RoundTrip(random).dump(), random.dump());
  r.tune.clear();
  r.start.clear();
  r.tune_all = true;
  const Json all = testing::TuneRunJson(r);
  EXPECT_EQ(RoundTrip(all).dump(), all.dump());
}

TEST(TuneRunFromJson, AHeaderItCannotReadIsNamedByItsKey) {
  testing::TestTune t;
  t.strategy = "chaser";
  t.tune = {{"keeper_line", {}, {}}};
  t.opponents = {{"idle", 1.0}};
  const Json header = testing::TuneRunJson(t);
  const auto error = [](const Json& h) -> std::string {
    try {
      TuneRunFromJson(h, "");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  Json missing = header;
  missing.erase("budget_games");
  EXPECT_EQ(error(missing), "the header has no 'run.budget_games'");
  Json dim = header;
  dim["tune"][0].erase("start");
  EXPECT_EQ(error(dim), "the header has no 'run.tune[].start'");
  Json typed = header;
  typed["seed"] = "one";
  EXPECT_NE(error(typed).find("is not a tuning run's"), std::string::npos)
      << error(typed);
}

}  // namespace
}  // namespace pitchlab
