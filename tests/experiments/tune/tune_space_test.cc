// The tuning run's search space from a strategy's declared parameter table.
#include "experiments/tune/tune_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "strategies/core/params_file.h"
#include "strategies/core/registry.h"
#include "tests/experiments/tune/tune_test_def.h"

namespace pitchlab {
namespace {

std::string ErrorOf(const testing::TestTune& def) {
  try {
    BuildTuneSpace(def, def.base_dir);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TuneSpaceTest, BoundsAndScalesComeFromTheTable) {
  testing::TestTune def;
  def.strategy = "principle";
  def.tune = {{"k1", {}, {}}, {"possession_distance", {}, {}}, {"position_gain", {}, {}}};
  const TuneSpace ts = BuildTuneSpace(def, def.base_dir);
  const ParamTable& table = *FindStrategy("principle")->params;
  ASSERT_EQ(ts.space.size(), 3u);
  EXPECT_EQ(ts.space[0].name, "k1");
  EXPECT_EQ(ts.space[0].lo, 0.0);
  EXPECT_EQ(ts.space[0].hi, 1.0);
  EXPECT_EQ(ts.space[1].lo, table.Find("possession_distance")->min);
  EXPECT_EQ(ts.space[1].hi, table.Find("possession_distance")->max);
  EXPECT_EQ(ts.space[1].scale, AxisScale::kLinear);
  // position_gain is declared on a log scale: the middle of the box is the geometric
  // mean.
  EXPECT_EQ(ts.space[2].scale, AxisScale::kLog);
  EXPECT_NEAR(ts.space.Decode(2, 0.5), std::sqrt(ts.space[2].lo * ts.space[2].hi), 1e-9);
  // The start point is the defaults.
  EXPECT_EQ(ts.start[0], std::get<double>(table.Find("k1")->default_value));
  EXPECT_FALSE(ts.space[0].integer);
}

TEST(TuneSpaceTest, IntegerParameterGetsIntegerCells) {
  testing::TestTune def;
  def.strategy = "random";
  def.tune = {{"interval", 10.0, 13.0}};
  const TuneSpace ts = BuildTuneSpace(def, def.base_dir);
  ASSERT_EQ(ts.space.size(), 1u);
  EXPECT_TRUE(ts.space[0].integer);
  // Four integers 10..13, each a quarter of [0, 1].
  EXPECT_EQ(ts.space.Decode(0, 0.1), 10.0);
  EXPECT_EQ(ts.space.Decode(0, 0.3), 11.0);
  EXPECT_EQ(ts.space.Decode(0, 0.99), 13.0);
  EXPECT_EQ(ts.SpecFor({12.0}), "random(interval=12)");
  // The default (30) lies outside the narrowed bounds: the start is clamped into them.
  EXPECT_EQ(ts.start[0], 13.0);
  const ParamValues v = ts.ValuesFor({11.0});
  EXPECT_EQ(v.GetInt("interval"), 11);
}

TEST(TuneSpaceTest, FixAllStartAndSpecText) {
  testing::TestTune def;
  def.strategy = "principle";
  def.tune_all = true;
  def.fixed = {{"k1", "0.6"}};
  def.start = {{"swap_margin", "0.2"}};
  const TuneSpace ts = BuildTuneSpace(def, def.base_dir);
  const ParamTable& table = *FindStrategy("principle")->params;
  std::size_t tunable = 0;
  for (const ParamSpec& s : table) tunable += s.tunable && s.IsNumber();
  EXPECT_EQ(ts.space.size(), tunable - 1);  // k1 is fixed, everything else tunable
  EXPECT_THROW(ts.space.IndexOf("k1"), std::invalid_argument);
  EXPECT_THROW(ts.space.IndexOf("ball_deceleration"),
               std::invalid_argument);  // declared fixed
  EXPECT_EQ(ts.start[ts.space.IndexOf("swap_margin")], 0.2);
  const std::string spec = ts.SpecFor(ts.start);
  EXPECT_EQ(spec.rfind("principle(k1=0.6,", 0), 0u) << spec;
  // The spec builds, and its values round-trip through best.toml's format.
  EXPECT_NO_THROW(MakeStrategy(spec));
  const ParamValues values = ts.ValuesFor(ts.start);
  EXPECT_EQ(values.GetDouble("k1"), 0.6);
  EXPECT_NE(FormatParamsToml(values).find("swap_margin = 0.2"), std::string::npos);
}

TEST(TuneSpaceTest, BadInputNamesTheFieldAndWhatIsAllowed) {
  testing::TestTune def;
  def.strategy = "principle";
  def.tune = {{"possesion_distance", {}, {}}};
  std::string e = ErrorOf(def);
  EXPECT_NE(e.find("tune:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'possession_distance'"), std::string::npos) << e;

  def.tune = {{"ball_deceleration", {}, {}}};
  e = ErrorOf(def);
  EXPECT_NE(e.find("not tunable"), std::string::npos) << e;

  def.tune = {{"k1", 0.5, 1.5}};
  e = ErrorOf(def);
  EXPECT_NE(e.find("declared range"), std::string::npos) << e;

  def.tune = {{"k1", {}, {}}};
  def.fixed = {{"k1", "0.5"}};
  EXPECT_NE(ErrorOf(def).find("both tuned and fixed"), std::string::npos);

  def.fixed.clear();
  def.start = {{"k1", "1.5"}};
  e = ErrorOf(def);
  EXPECT_NE(e.find("k1"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1]"), std::string::npos) << e;

  def.start = {{"swap_margin", "0.1"}};
  EXPECT_NE(ErrorOf(def).find("start: parameter 'swap_margin' is not tuned"),
            std::string::npos);

  def.start.clear();
  def.strategy = "principel";
  e = ErrorOf(def);
  EXPECT_NE(e.find("did you mean 'principle'"), std::string::npos) << e;
}

TEST(TuneSpaceTest, CommandLineForms) {
  bool all = false;
  const std::vector<TunedParam> t = ParseTuneList("k1, swap_margin=0.1:0.3", &all);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_FALSE(all);
  EXPECT_EQ(t[1].name, "swap_margin");
  EXPECT_EQ(*t[1].lo, 0.1);
  EXPECT_EQ(*t[1].hi, 0.3);
  EXPECT_TRUE(ParseTuneList("all", &all).empty());
  EXPECT_TRUE(all);
  EXPECT_THROW(ParseTuneList("k1=0.1", &all), std::invalid_argument);

  const auto a = ParseAssignments("k1=0.05,swap_margin=0.1", "--start");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].second, "0.05");
  EXPECT_THROW(ParseAssignments("k1", "--start"), std::invalid_argument);
  // A name given twice is refused naming it (toml++ garbled it: "k1k1").
  try {
    ParseAssignments("k1=0.1, k1=0.2", "--start");
    ADD_FAILURE() << "a name given twice accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "--start: 'k1' is given twice in 'k1=0.1, k1=0.2' (items 1 and 2); give "
                 "each name once");
  }

  const auto o = ParseOpponents("simurosot_default:3; chaser(speed=1.5);wall:0.5");
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].spec, "simurosot_default");
  EXPECT_EQ(o[0].weight, 3.0);
  EXPECT_EQ(o[1].spec, "chaser(speed=1.5)");
  EXPECT_EQ(o[1].weight, 1.0);
  EXPECT_EQ(o[2].weight, 0.5);
  EXPECT_THROW(ParseOpponents("chaser:-1"), std::invalid_argument);
  EXPECT_THROW(ParseOpponents(" ; "), std::invalid_argument);
  // An empty item is a typo, never an opponent dropped in silence.
  for (const char* text : {"idle;;wall", "idle;", ";idle"}) {
    try {
      ParseOpponents(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--against: '" + std::string(text) +
                                           "' has an empty item"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace pitchlab
