// Experiment config validation: every error names file:line:column and the key, says
// what is allowed, and stops before any game.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "engine/match_config_json.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/series/series_section.h"

namespace pitchlab {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseExperimentConfig(text, "exp.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigValidation, UnknownTopLevelKeyHasPositionAndSuggestion) {
  const std::string e = ErrorOf(
      "kind = \"series\"\n"
      "pairz = 3\n"
      "[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  EXPECT_NE(e.find("exp.toml:2:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'pairz'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'pairs'"), std::string::npos) << e;
}

TEST(ConfigValidation, UnknownKeyInSectionNamesSectionAndColumn) {
  const std::string e = ErrorOf(
      "kind = \"series\"\n"
      "[series]\nhome = \"chaser\"\naway = \"wall\"\n  prefix_pair = 2\n");
  EXPECT_NE(e.find("exp.toml:5:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("'series.prefix_pair'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'prefix_pairs'"), std::string::npos) << e;
}

TEST(ConfigValidation, WrongTypeSaysWhatIsAllowed) {
  const std::string e = ErrorOf(
      "kind = \"series\"\nminutes = \"long\"\n[series]\nhome = \"chaser\"\naway = "
      "\"wall\"\n");
  EXPECT_NE(e.find("exp.toml:2:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'minutes'"), std::string::npos) << e;
  EXPECT_NE(e.find("must be a number in [0.01, 120], got a string"), std::string::npos)
      << e;
}

TEST(ConfigValidation, OutOfRange) {
  const std::string e = ErrorOf(
      "kind = \"series\"\npairs = 0\n[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  EXPECT_NE(e.find("exp.toml:2:9:"), std::string::npos) << e;
  EXPECT_NE(e.find("must be an integer in [1, 10000000], got 0"), std::string::npos) << e;
}

TEST(ConfigValidation, MissingRequired) {
  EXPECT_NE(ErrorOf("pairs = 2\n").find("missing required key 'kind'"),
            std::string::npos);
  const std::string e = ErrorOf("kind = \"series\"\n[series]\nhome = \"chaser\"\n");
  EXPECT_NE(e.find("missing required key 'series.away'"), std::string::npos) << e;
}

TEST(ConfigValidation, BadChoiceAndBadSpecAndSweepParameter) {
  const std::string kind = ErrorOf("kind = \"sweeep\"\n");
  EXPECT_NE(kind.find("must be one of series, sprt, sweep, "), std::string::npos) << kind;
  EXPECT_NE(kind.find("did you mean 'sweep'"), std::string::npos) << kind;
  const std::string spec =
      ErrorOf("kind = \"series\"\n[series]\nhome = \"chaserr\"\naway = \"wall\"\n");
  EXPECT_NE(spec.find("exp.toml:3:8: key 'series.home'"), std::string::npos) << spec;
  EXPECT_NE(spec.find("chaser"), std::string::npos) << spec;
  const std::string param = ErrorOf(
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\nopponents = [\"idle\"]\n"
      "[[sweep.params]]\nname = \"k11\"\nmin = 0.0\nmax = 1.0\nstep = 0.5\n");
  EXPECT_NE(param.find("exp.toml:6:8: key 'sweep.params[0].name'"), std::string::npos)
      << param;
  EXPECT_NE(param.find("did you mean 'k1'"), std::string::npos) << param;
  const std::string range = ErrorOf(
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\nopponents = [\"idle\"]\n"
      "[[sweep.params]]\nname = \"k1\"\nmin = 0.0\nmax = 1.5\nstep = 0.5\n");
  EXPECT_NE(range.find("key 'sweep.params[0].max': must be a number in [0, 1], got 1.5"),
            std::string::npos)
      << range;
}

TEST(ConfigValidation, SweepWeightsMarksAndSlicesAreChecked) {
  const std::string head =
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\nopponents = [\"idle\", "
      "\"wall\"]\n";
  const std::string k1 = "[[sweep.params]]\nname = \"k1\"\nvalues = [0.5, 1.0]\n";
  const std::string count = ErrorOf(head + "weights = [1.0]\n" + k1);
  EXPECT_NE(
      count.find(
          "exp.toml:5:11: key 'sweep.weights': needs one weight per opponent (2), got 1"),
      std::string::npos)
      << count;
  const std::string zero = ErrorOf(head + "weights = [1.0, 0]\n" + k1);
  EXPECT_NE(zero.find("every weight must be a finite number > 0"), std::string::npos)
      << zero;
  const std::string mark = ErrorOf(head + k1 + "mark = 1.5\n");
  EXPECT_NE(mark.find("key 'sweep.params[0].mark': must be a number in [0, 1], got 1.5"),
            std::string::npos)
      << mark;
  const std::string label = ErrorOf(head + k1 + "mark_label = \"paper\"\n");
  EXPECT_NE(label.find("labels a mark: give mark too"), std::string::npos) << label;
  const std::string slices =
      ErrorOf(head + "design = \"slices\"\n" + k1 +
              "[[sweep.params]]\nname = \"match.camera.position_noise\"\nvalues = [0.0, "
              "0.002]\n");
  EXPECT_NE(slices.find("a slices design sweeps the strategy's parameters"),
            std::string::npos)
      << slices;
  const std::string pool = ErrorOf(
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\npool = "
      "\"no_such_pool.toml\"\n" +
      k1);
  EXPECT_NE(pool.find("exp.toml:4:8: key 'sweep.pool': pool file 'no_such_pool.toml'"),
            std::string::npos)
      << pool;
  const std::string two_d = ErrorOf(
      head + k1 +
      "mark = 0.75\n[[sweep.params]]\nname = \"swap_margin\"\nvalues = [0.1, 0.2]\n");
  EXPECT_NE(
      two_d.find("it goes with a 1-parameter grid or a slices design, not a 2-D grid"),
      std::string::npos)
      << two_d;
  // Three parameters in slices are fine (a grid takes two at most).
  EXPECT_EQ(ErrorOf(head + "design = \"slices\"\n" + k1 +
                    "[[sweep.params]]\nname = \"swap_margin\"\nvalues = [0.1]\n"
                    "[[sweep.params]]\nname = \"max_speed\"\nvalues = [2, 3]\n"),
            "");
}

TEST(ConfigValidation, KeepReplaysIsASelectionWithItsPosition) {
  const std::string e = ErrorOf(
      "kind = \"series\"\nkeep_replays = \"own_gaols\"\n"
      "[series]\nhome = \"chaser\"\naway = \"wall\"\n");
  EXPECT_NE(e.find("exp.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("own_gaols"), std::string::npos) << e;
  const std::string tune = ErrorOf(
      "kind = \"tune\"\nkeep_replays = \"all\"\n"
      "[tune]\nparams = [\"k1\"]\nopponents = [\"chaser\"]\n");
  EXPECT_NE(tune.find("keep_replays is for kinds series, sprt, sweep, "),
            std::string::npos)
      << tune;
  const ExperimentConfig ok = ParseExperimentConfig(
      "kind = \"series\"\nkeep_replays = \"own_goals\"\n"
      "[series]\nhome = \"chaser\"\naway = \"wall\"\n",
      "exp.toml");
  EXPECT_EQ(ok.keep_replays.text(), "own_goals");
  EXPECT_EQ(ResolvedConfigJson(ok)["keep_replays"], "own_goals");
}

TEST(ConfigValidation, SectionOfAnotherKindIsRefused) {
  const std::string e = ErrorOf(
      "kind = \"series\"\n[series]\nhome = \"chaser\"\naway = "
      "\"wall\"\n[sweep]\nstrategy = \"x\"\n");
  EXPECT_NE(e.find("section [sweep] does not belong to kind 'series'"), std::string::npos)
      << e;
}

TEST(ConfigDefaults, ResolvedConfigHoldsEveryDefault) {
  const ExperimentConfig c = ParseExperimentConfig(
      "kind = \"series\"\n[series]\nhome = \"chaser\"\naway = \"wall\"\n",
      "dir/my_exp.toml");
  EXPECT_EQ(c.name, "my_exp");
  EXPECT_EQ(c.pairs, 10);
  EXPECT_DOUBLE_EQ(c.minutes, 10.0);
  EXPECT_EQ(c.seed, 1u);
  const nlohmann::ordered_json j = ResolvedConfigJson(c);
  EXPECT_EQ(j["pairs"], 10);
  EXPECT_EQ(j["minutes"], 10.0);
  // "match" is the whole match config, every condition at its default.
  EXPECT_EQ(j["match"], nlohmann::ordered_json::parse(MatchConfigJson(MatchConfig{})));
  EXPECT_EQ(j["match"]["field"]["name"], "mirosot");
  EXPECT_EQ(j["match"]["camera"]["latency_ticks"], 0);
  EXPECT_FALSE(j.contains("match_config"));
  EXPECT_EQ(j["series"]["prefix_pairs"], 0);
  EXPECT_EQ(j["series"]["compare_paper"], false);
  EXPECT_DOUBLE_EQ(j["match"]["half_duration"].get<double>(), 300.0);
  // Specs resolve to every parameter.
  const std::string chaser = j["resolved"]["chaser"].get<std::string>();
  EXPECT_EQ(chaser.rfind("chaser(", 0), 0u);
  EXPECT_NE(chaser.find("max_speed="), std::string::npos);
}

TEST(ConfigValidation, EmptyAndDuplicateListItemsAreRefusedNamingTheEntry) {
  const std::string empty = ErrorOf(
      "kind = \"tournament\"\n[tournament]\nentrants = [\"chaser\", \" \", "
      "\"wall\"]\n");
  EXPECT_NE(empty.find("exp.toml:3:12: key 'tournament.entrants': entry 2 is an empty "
                       "spec"),
            std::string::npos)
      << empty;
  const std::string tune_twice = ErrorOf(
      "kind = \"tune\"\n[tune]\nstrategy = \"chaser\"\nparams = [\"keeper_line\"]\n"
      "opponents = [\"idle\", \"wall\", \"idle\"]\nbudget_games = 1000\n");
  EXPECT_NE(tune_twice.find("key 'tune.opponents': opponents 1 and 3 have the same name "
                            "'idle'"),
            std::string::npos)
      << tune_twice;
  const std::string head =
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\nopponents = [\"idle\"]\n"
      "[[sweep.params]]\nname = \"k1\"\n";
  const std::string values = ErrorOf(head + "values = [0.5, 1.0, 0.5]\n");
  EXPECT_NE(values.find("key 'sweep.params[0].values': value 0.5 is given twice "
                        "(entries 1 and 3)"),
            std::string::npos)
      << values;
  EXPECT_EQ(ErrorOf(head + "values = [0.5, 1.0, 0.75]\n"), "");
  const std::string sweep_twice = ErrorOf(
      "kind = \"sweep\"\n[sweep]\nstrategy = \"principle\"\nopponents = [\"wall\", "
      "\"wall(name=wall)\"]\n[[sweep.params]]\nname = \"k1\"\nvalues = [0.5]\n");
  EXPECT_NE(
      sweep_twice.find("key 'sweep.opponents': opponents 1 and 2 have the same name "
                       "'wall'"),
      std::string::npos)
      << sweep_twice;
}

TEST(ConfigDefaults, OverridesReplaceSizeKnobs) {
  ConfigOverrides o;
  o.pairs = 3;
  o.minutes = 0.5;
  const ExperimentConfig c = ParseExperimentConfig(
      "kind = \"series\"\npairs = 100\nminutes = 5\n[series]\nhome = \"chaser\"\naway = "
      "\"wall\"\n"
      "prefix_pairs = 5\n",
      "x.toml", o);
  EXPECT_EQ(c.pairs, 3);
  EXPECT_DOUBLE_EQ(c.minutes, 0.5);
  EXPECT_EQ(c.Section<SeriesSection>().prefix_pairs, 3);  // clipped to the run
  EXPECT_DOUBLE_EQ(c.match.half_duration, 15.0);
}

}  // namespace
}  // namespace pitchlab
