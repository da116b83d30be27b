// Match conditions in experiment configs and on the command line: the [match] table
// takes every key of the table (engine/match_config_fields.h) as dotted keys or
// sub-tables, errors give file:line:column, `run --match` overrides it, sweeps over
// match.KEY are validated against the table, and `pitchlab conditions` lists it all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/number_format.h"
#include "engine/match_config_fields.h"
#include "engine/match_config_json.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/sweep/sweep_section.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSeries =
    "kind = \"series\"\n[series]\nhome = \"chaser\"\naway = \"wall\"\n";

ExperimentConfig Parse(const std::string& text, const ConfigOverrides& o = {}) {
  return ParseExperimentConfig(text, "exp.toml", o);
}

std::string ErrorOf(const std::string& text, const ConfigOverrides& o = {}) {
  try {
    Parse(text, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST(MatchTable, DottedKeysAndSubTablesSetTheConditions) {
  // TOML cannot hold `field = "vsss"` and a field table at once: with field.* keys the
  // preset is the table's name.
  const ExperimentConfig c = Parse(std::string(kSeries) +
                                   "[match]\n"
                                   "camera.position_noise = 0.002\n"
                                   "referee.stalemate_time = 8\n"
                                   "[match.robot]\n"
                                   "max_wheel_speed = 2.5\n"
                                   "[match.field]\n"
                                   "goal_width = 0.35\n"
                                   "name = \"vsss\"\n");
  EXPECT_EQ(c.match.field.name, "vsss");
  EXPECT_EQ(c.match.field.length, FieldPreset("vsss").length);
  EXPECT_EQ(c.match.field.goal_width, 0.35);  // after the preset, whatever the order
  EXPECT_EQ(c.match.camera.position_noise, 0.002);
  EXPECT_EQ(c.match.referee.stalemate_time, 8.0);
  EXPECT_EQ(c.match.robot.max_wheel_speed, 2.5);
  EXPECT_EQ(c.match.half_duration, 300.0);  // minutes' default
  // The resolved config records the whole match config.
  EXPECT_EQ(ResolvedConfigJson(c)["match"], MatchConfigJsonObject(c.match));
  EXPECT_EQ(Parse(std::string(kSeries) + "[match]\nfield = \"vsss\"\n").match.field,
            FieldPreset("vsss"));
}

// A config with every key of the table set off its default, written as [match.GROUP]
// sub-tables, reads back as that config: every key is accepted.
TEST(MatchTable, EveryKeyOfTheTableIsAccepted) {
  MatchConfig expected;
  SetMatchField(expected, "field", "vsss");
  for (const MatchField& f : MatchFields()) {
    if (!f.IsNumber()) continue;
    const double d = std::get<double>(GetMatchField(expected, f));
    double v = d == 0.0 ? f.min + 0.01 * (f.max - f.min) : d * 0.97;
    if (f.type == MatchFieldType::kInteger) v = f.InRange(d + 1) ? d + 1 : d - 1;
    SetMatchField(expected, f, v);
  }
  // The match length is the top level's minutes, never half_duration itself.
  std::string toml =
      "kind = \"series\"\nminutes = " + FormatDouble(expected.half_duration / 30.0) +
      "\n";
  std::string top, groups;
  const nlohmann::ordered_json json = MatchConfigJsonObject(expected);
  for (const auto& [key, value] : json.items()) {
    if (key == "half_duration") continue;
    if (value.is_object()) {
      groups += "[match." + key + "]\n";
      for (const auto& [k, v] : value.items()) groups += k + " = " + v.dump() + "\n";
    } else {
      top += key + " = " + value.dump() + "\n";
    }
  }
  toml += "[match]\n" + top + groups + "[series]\nhome = \"chaser\"\naway = \"wall\"\n";
  const ExperimentConfig c = Parse(toml);
  expected.half_duration = c.minutes * 30.0;  // minutes * 30 s, to the last bit
  EXPECT_TRUE(c.match == expected) << MatchConfigJson(c.match);
}

TEST(MatchTable, ErrorsHavePositionKeyAllowedAndSuggestion) {
  std::string e = ErrorOf(std::string(kSeries) + "[match]\ncamera.positon_noise = 0.1\n");
  EXPECT_HAS(e, "exp.toml:6:8:");
  EXPECT_HAS(e, "unknown key 'match.camera.positon_noise' in [match]");
  EXPECT_HAS(e, "allowed: camera.position_noise, camera.heading_noise");
  EXPECT_HAS(e, "did you mean 'camera.position_noise'");

  e = ErrorOf(std::string(kSeries) + "[match.camera]\nposition_noise = 0.5\n");
  EXPECT_HAS(e, "exp.toml:6:18:");
  EXPECT_HAS(
      e, "key 'match.camera.position_noise': must be a number in [0, 0.1] (m), got 0.5");

  e = ErrorOf(std::string(kSeries) + "[match]\nsubsteps = 1.5\n");
  EXPECT_HAS(e, "exp.toml:6:12:");
  EXPECT_HAS(e, "key 'match.substeps': must be an integer in [1, 64], got a float");

  e = ErrorOf(std::string(kSeries) + "[match]\nmax_closing_per_substep = 0\n");
  EXPECT_HAS(e, "must be a number in (0, 0.05] (m), got 0");

  e = ErrorOf(std::string(kSeries) + "[match]\nfield = \"vss\"\n");
  EXPECT_HAS(e, "exp.toml:6:9:");
  EXPECT_HAS(e, "must be one of mirosot, vsss; got 'vss'; did you mean 'vsss'?");

  // The old keys are gone.
  e = ErrorOf(std::string(kSeries) + "[match]\ncamera_noise = 0.001\n");
  EXPECT_HAS(e, "exp.toml:6:1: unknown key 'match.camera_noise' in [match]");

  // Ranges of single keys pass; the field must still fit together.
  e = ErrorOf(std::string(kSeries) + "[match]\nfield.goal_width = 1.9\n");
  EXPECT_HAS(e, "exp.toml:5:1: [match]: match config: field.goal_width = 1.9");
  EXPECT_HAS(e, "field.width");
}

// The statistics' definitions are named in [match.stats]; bad names and non-strings
// name the key, the value and the allowed names.
TEST(MatchTable, StatsDefinitionsByName) {
  const ExperimentConfig c = Parse(std::string(kSeries) +
                                   "[match.stats]\npossession = \"last_touch\"\n"
                                   "stalemates = \"half\"\n");
  EXPECT_EQ(c.match.stats.possession, PossessionDefinition::kLastTouch);
  EXPECT_EQ(c.match.stats.stalemates, StalemateAttribution::kHalf);
  EXPECT_EQ(c.match.stats.passes, PassDefinition::kControl);
  std::string e = ErrorOf(std::string(kSeries) + "[match.stats]\npasses = \"touches\"\n");
  EXPECT_HAS(e, "key 'match.stats.passes': must be one of control, touch; got 'touches'");
  EXPECT_HAS(e, "did you mean 'touch'");
  e = ErrorOf(std::string(kSeries) + "[match.stats]\nstalemates = 2\n");
  EXPECT_HAS(e,
             "key 'match.stats.stalemates': must be one of pinning, half, nobody, got an "
             "integer");
}

// The match length has one unit: minutes, the whole match. half_duration (s per
// half) is recorded, never set: in [match] and in --match it is refused, naming minutes.
TEST(MatchTable, TheMatchLengthIsMinutesOnly) {
  const ExperimentConfig c = Parse("minutes = 1.5\n" + std::string(kSeries));
  EXPECT_EQ(c.match.half_duration, 45.0);
  EXPECT_EQ(c.minutes, 1.5);
  const std::string e = ErrorOf(std::string(kSeries) + "[match]\nhalf_duration = 45\n");
  EXPECT_HAS(e,
             "exp.toml:6:1: key 'match.half_duration': the match length is set by "
             "minutes (the whole match, two equal halves");
  EXPECT_HAS(e, "write minutes = N");
  // --minutes, the quick-look knob, wins over the file's minutes.
  ConfigOverrides o;
  o.minutes = 0.5;
  EXPECT_EQ(Parse("minutes = 1.5\n" + std::string(kSeries), o).match.half_duration, 15.0);
  o.match = {"half_duration=60"};
  EXPECT_HAS(ErrorOf(kSeries, o),
             "--match half_duration=60: the match length is set by minutes");
}

TEST(MatchTable, CommandLineOverridesTheFile) {
  ConfigOverrides o;
  o.match = {"camera.position_noise=0.003", "field=mirosot"};
  const ExperimentConfig c = Parse(std::string(kSeries) +
                                       "[match]\nfield.name = \"vsss\"\n"
                                       "camera.position_noise = 0.001\n"
                                       "field.goal_width = 0.3\n",
                                   o);
  EXPECT_EQ(c.match.camera.position_noise, 0.003);
  EXPECT_EQ(c.match.field.name, "mirosot");
  EXPECT_EQ(c.match.field.length, FieldPreset("mirosot").length);
  EXPECT_EQ(c.match.field.goal_width, 0.3);  // explicit keys still override the preset
  o.match = {"camera.position_noise=0.3"};
  EXPECT_HAS(ErrorOf(kSeries, o),
             "--match camera.position_noise=0.3: match condition "
             "'camera.position_noise' must be a number in [0, 0.1] (m), got 0.3");
}

constexpr const char* kMatchSweep =
    "kind = \"sweep\"\n[sweep]\nstrategy = \"chaser\"\nopponents = [\"wall\"]\n"
    "[[sweep.params]]\n";

TEST(MatchTable, SweepsOverMatchConditionsAreCheckedAgainstTheTable) {
  const ExperimentConfig c =
      Parse(std::string(kMatchSweep) +
            "name = \"match.camera.latency_ticks\"\nmin = 0\nmax = 4\nstep = 2\n");
  ASSERT_EQ(c.Section<SweepSection>().params.size(), 1u);
  EXPECT_TRUE(c.Section<SweepSection>().params[0].IsMatchCondition());
  EXPECT_TRUE(c.Section<SweepSection>().params[0].integer);
  std::string e =
      ErrorOf(std::string(kMatchSweep) + "name = \"match.camera.positon_noise\"\n");
  EXPECT_HAS(e, "exp.toml:6:8: key 'sweep.params[0].name': unknown match condition");
  EXPECT_HAS(e, "did you mean 'camera.position_noise'");
  e = ErrorOf(std::string(kMatchSweep) + "name = \"match.field\"\nvalues = [1, 2]\n");
  EXPECT_HAS(e, "only numbers can be swept");
  e = ErrorOf(std::string(kMatchSweep) +
              "name = \"match.camera.position_noise\"\nmin = 0\nmax = 0.5\ncount = 2\n");
  EXPECT_HAS(e, "exp.toml:8:7: key 'sweep.params[0].max'");
  e = ErrorOf(
      std::string(kMatchSweep) +
      "name = \"match.max_closing_per_substep\"\nmin = 0\nmax = 0.01\ncount = 2\n");
  EXPECT_HAS(e, "key 'sweep.params[0].min'");
  EXPECT_HAS(e, "(0, 0.05] (m)");
  // Every point must be a valid config: a goal as wide as the field is not.
  e = ErrorOf(std::string(kMatchSweep) +
              "name = \"match.field.goal_width\"\nvalues = [0.4, 1.9]\n");
  EXPECT_HAS(e,
             "the swept match conditions do not fit the [match] config at "
             "field.goal_width = 1.9");
}

// Two sweep points that differ only in camera noise play different games on the same
// seeds, and points.csv has the condition's column.
TEST(MatchTable, SweepOverCameraNoisePlaysEachPointUnderItsOwnConditions) {
  const fs::path dir = fs::path(PITCHLAB_BINARY_DIR) / "test_tmp" / "match_sweep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cfg = dir / "noise_sweep.toml";
  std::ofstream(cfg) << "kind = \"sweep\"\nseed = 3\npairs = 1\nminutes = 0.1\n"
                        "[sweep]\nstrategy = \"principle\"\nopponents = [\"chaser\"]\n"
                        "[[sweep.params]]\nname = \"match.camera.position_noise\"\n"
                        "values = [0.0, 0.01]\n";
  const auto r = testing::RunPitchlab(
      "run " + cfg.string() + " --quiet --threads 2 --out " + (dir / "out").string(),
      true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream games(dir / "out" / "games.jsonl");
  std::string line;
  std::getline(games, line);
  const auto header = nlohmann::json::parse(line);
  EXPECT_EQ(header["run"]["point_match"][1]["camera.position_noise"], 0.01) << line;
  std::map<int, std::vector<std::string>> hashes;  // encounter (point) -> game hashes
  while (std::getline(games, line)) {
    const auto g = nlohmann::json::parse(line);
    hashes[g["encounter"].get<int>()].push_back(g["hash"].get<std::string>());
  }
  ASSERT_EQ(hashes.size(), 2u);
  ASSERT_EQ(hashes[0].size(), 2u);
  EXPECT_NE(hashes[0][0], hashes[1][0]);  // same seed and teams, other camera noise
  EXPECT_NE(hashes[0][1], hashes[1][1]);
  std::ifstream csv(dir / "out" / "points.csv");
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("point,match.camera.position_noise,opponent,", 0), 0u) << line;
}

TEST(ConditionsCommand, ListsEveryConditionWithUnitDefaultAndRange) {
  const auto r = testing::RunPitchlab("conditions");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const MatchField& f : MatchFields()) EXPECT_HAS(r.out, "\n" + f.key + " ");
  EXPECT_HAS(r.out, "camera.position_noise");
  EXPECT_HAS(r.out, "[0, 0.1]");
  const auto j = testing::RunPitchlab("conditions --json");
  ASSERT_EQ(j.exit_code, 0) << j.out;
  const auto list = nlohmann::json::parse(j.out);
  ASSERT_EQ(list.size(), MatchFields().size());
  EXPECT_EQ(list[0]["key"], "field");
  EXPECT_EQ(list[0]["default"], "mirosot");
  for (const auto& c : list) {
    if (c["key"] == "max_closing_per_substep") {
      EXPECT_EQ(c["unit"], "m");
      EXPECT_EQ(c["default"], 0.008);
      EXPECT_EQ(c["allowed"], "(0, 0.05]");
      EXPECT_EQ(c["min_open"], true);
    }
  }
}

TEST(MatchFlag, CommandsTakeMatchConditionsAndRefuseTheOldFlags) {
  const auto ok = testing::RunPitchlab(
      "match --home chaser --away idle --minutes 0.1 --json --quiet "
      "--match field=vsss --match camera.latency_ticks=2");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  const auto plain = testing::RunPitchlab(
      "match --home chaser --away idle --minutes 0.1 --json --quiet");
  EXPECT_NE(nlohmann::json::parse(ok.out)["games"][0]["hash"],
            nlohmann::json::parse(plain.out)["games"][0]["hash"]);
  const auto bad = testing::RunPitchlab(
      "match --home chaser --away idle --match camera.positon_noise=0.1", true);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_HAS(bad.out, "did you mean 'camera.position_noise'");
  for (const char* old : {"--field vsss", "--camera-noise 0.01", "--latency 2"}) {
    const auto r = testing::RunPitchlab(
        std::string("match --home chaser --away idle --minutes 0.1 ") + old, true);
    EXPECT_NE(r.exit_code, 0) << old;
  }
  const auto t = testing::RunPitchlab(
      "tournament --entrants 'chaser;idle' --pairs 1 --match substeps=0 --quiet", true);
  EXPECT_NE(t.exit_code, 0);
  EXPECT_HAS(t.out,
             "--match substeps=0: match condition 'substeps' must be an integer "
             "in [1, 64], got 0");
}

}  // namespace
}  // namespace pitchlab
