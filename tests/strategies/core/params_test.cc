// Parameter tables: declarations, typed values, and the errors for bad user values.
#include "strategies/core/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "base/number_format.h"
#include "base/suggest.h"

namespace pitchlab {
namespace {

const ParamTable& TestTable() {
  static const ParamTable table =
      ParamTable()
          .Double("speed", 1.5, 0.1, 3.0, "m/s", "cruise speed")
          .Double("gain", 2.0, 0.5, 20.0, "1/s", "a gain")
          .Log()
          .Int("interval", 30, 1, 600, "ticks", "decisions between changes")
          .Bool("guard", true, "slow down near walls")
          .String("label", "x", "a free text")
          .NestedStrategy("inner", "idle", "the wrapped strategy")
          .Double("fixed_thing", 0.5, 0.0, 1.0, "", "not for tuning")
          .Fixed();
  return table;
}

std::string ParseMessage(const std::string& name, const std::string& text) {
  try {
    ParseParamValue("demo", *TestTable().Find(name), text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTableTest, KeepsDeclarationOrderAndAttributes) {
  const ParamTable& t = TestTable();
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t.Names(), (std::vector<std::string>{"speed", "gain", "interval", "guard",
                                                 "label", "inner", "fixed_thing"}));
  const ParamSpec& speed = *t.Find("speed");
  EXPECT_EQ(speed.type, ParamType::kDouble);
  EXPECT_EQ(std::get<double>(speed.default_value), 1.5);
  EXPECT_EQ(speed.min, 0.1);
  EXPECT_EQ(speed.max, 3.0);
  EXPECT_EQ(speed.unit, "m/s");
  EXPECT_EQ(speed.help, "cruise speed");
  EXPECT_TRUE(speed.tunable);
  EXPECT_EQ(speed.scale, Scale::kLinear);
  EXPECT_EQ(t.Find("gain")->scale, Scale::kLog);
  EXPECT_TRUE(t.Find("interval")->tunable);
  EXPECT_EQ(t.Find("interval")->type, ParamType::kInt);
  EXPECT_FALSE(t.Find("guard")->tunable);
  EXPECT_FALSE(t.Find("label")->tunable);
  EXPECT_EQ(t.Find("inner")->type, ParamType::kStrategy);
  EXPECT_FALSE(t.Find("fixed_thing")->tunable);
  EXPECT_EQ(t.Find("nope"), nullptr);
}

TEST(ParamTableTest, DefaultsHoldEveryParameter) {
  const ParamValues v = TestTable().Defaults("demo");
  EXPECT_EQ(v.owner(), "demo");
  EXPECT_EQ(v.size(), TestTable().size());
  EXPECT_EQ(v.GetDouble("speed"), 1.5);
  EXPECT_EQ(v.GetInt("interval"), 30);
  EXPECT_EQ(v.GetDouble("interval"), 30.0);  // an integer reads as a double too
  EXPECT_TRUE(v.GetBool("guard"));
  EXPECT_EQ(v.GetString("label"), "x");
  EXPECT_EQ(v.GetStrategy("inner"), "idle");
}

TEST(ParamTableTest, BadDeclarationsAreLogicErrors) {
  EXPECT_THROW(ParamTable().Double("x", 5.0, 0.0, 1.0, "", "out of range"),
               std::logic_error);
  EXPECT_THROW(ParamTable().Double("x", 0.5, 1.0, 0.0, "", "min > max"),
               std::logic_error);
  EXPECT_THROW(ParamTable().Double("x", 0.5, 0.0, 1.0, "", "log from 0").Log(),
               std::logic_error);
  EXPECT_THROW(ParamTable().Double("bad-name", 0.5, 0.0, 1.0, "", "h"), std::logic_error);
  EXPECT_THROW(ParamTable().Double("params", 0.5, 0.0, 1.0, "", "reserved"),
               std::logic_error);
  EXPECT_THROW(ParamTable().Double("x", 0.5, 0.0, 1.0, "", ""), std::logic_error);
  EXPECT_THROW(ParamTable().Bool("x", true, "h").Bool("x", false, "h"), std::logic_error);
  EXPECT_THROW(ParamTable().Fixed(), std::logic_error);
  EXPECT_THROW(ParamTable().String("s", "", "h").Tunable(), std::logic_error);
  EXPECT_THROW(ParamTable().Include(TestTable()).Include(TestTable()), std::logic_error);
  EXPECT_NO_THROW(ParamTable().Bool("b", true, "h").Tunable());
}

TEST(ParamValueTest, ParsesEachType) {
  const ParamTable& t = TestTable();
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "0.8")), 0.8);
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "2")), 2.0);
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "+1.25")), 1.25);
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "25e-1")), 2.5);
  EXPECT_EQ(std::get<std::int64_t>(ParseParamValue("demo", *t.Find("interval"), "600")),
            600);
  EXPECT_EQ(std::get<bool>(ParseParamValue("demo", *t.Find("guard"), "false")), false);
  EXPECT_EQ(std::get<std::string>(ParseParamValue("demo", *t.Find("label"), "a b")),
            "a b");
  EXPECT_EQ(std::get<std::string>(ParseParamValue("demo", *t.Find("inner"), "chaser")),
            "chaser");
  // The bounds are inclusive.
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "0.1")), 0.1);
  EXPECT_EQ(std::get<double>(ParseParamValue("demo", *t.Find("speed"), "3")), 3.0);
}

TEST(ParamValueTest, WrongTypeNamesStrategyParameterAndWhatIsAllowed) {
  EXPECT_EQ(ParseMessage("speed", "fast"),
            "strategy 'demo': parameter 'speed' must be a number in [0.1, 3] (m/s), got "
            "'fast'");
  EXPECT_EQ(
      ParseMessage("interval", "1.5"),
      "strategy 'demo': parameter 'interval' must be an integer in [1, 600] (ticks), "
      "got '1.5'");
  EXPECT_EQ(ParseMessage("guard", "yes"),
            "strategy 'demo': parameter 'guard' must be true or false, got 'yes'");
  for (const char* bad : {"", "1.0.0", "0x10", "nan", "inf", "-inf", "1,5", "1e"}) {
    EXPECT_NE(ParseMessage("speed", bad), "") << bad;
  }
  EXPECT_NE(ParseMessage("interval", "3e1"), "");
  EXPECT_NE(ParseMessage("guard", "1"), "");
  EXPECT_NE(ParseMessage("guard", "True"), "");
}

TEST(ParamValueTest, OutOfRangeSaysTheRangeAndUnit) {
  EXPECT_EQ(
      ParseMessage("speed", "5"),
      "strategy 'demo': parameter 'speed' must be a number in [0.1, 3] (m/s), got 5");
  EXPECT_EQ(ParseMessage("speed", "-0.2"),
            "strategy 'demo': parameter 'speed' must be a number in [0.1, 3] (m/s), got "
            "-0.2");
  EXPECT_EQ(
      ParseMessage("interval", "0"),
      "strategy 'demo': parameter 'interval' must be an integer in [1, 600] (ticks), "
      "got 0");
  EXPECT_EQ(ParseMessage("fixed_thing", "2"),
            "strategy 'demo': parameter 'fixed_thing' must be a number in [0, 1], got 2");
}

TEST(ParamValueTest, CheckAcceptsIntegersForDoublesOnly) {
  const ParamTable& t = TestTable();
  EXPECT_EQ(std::get<double>(CheckParamValue("demo", *t.Find("speed"), std::int64_t{2})),
            2.0);
  EXPECT_THROW(CheckParamValue("demo", *t.Find("interval"), 2.0), std::invalid_argument);
  EXPECT_THROW(CheckParamValue("demo", *t.Find("guard"), std::int64_t{1}),
               std::invalid_argument);
  EXPECT_THROW(CheckParamValue("demo", *t.Find("label"), 1.0), std::invalid_argument);
  EXPECT_THROW(CheckParamValue("demo", *t.Find("speed"), std::string("1")),
               std::invalid_argument);
  EXPECT_THROW(
      CheckParamValue("demo", *t.Find("speed"), std::numeric_limits<double>::quiet_NaN()),
      std::invalid_argument);
}

TEST(ParamValueTest, UnknownParameterListsAllowedAndSuggests) {
  const std::string m = UnknownParamMessage("demo", TestTable(), "sped");
  EXPECT_EQ(m,
            "strategy 'demo' has no parameter 'sped'; allowed: params, speed, gain, "
            "interval, guard, label, inner, fixed_thing; did you mean 'speed'?");
  // Nothing close: no suggestion.
  const std::string far = UnknownParamMessage("demo", TestTable(), "zzzzzz");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(ParamValuesTest, GettersThrowForUndeclaredOrOtherTypes) {
  const ParamValues v = TestTable().Defaults("demo");
  try {
    v.GetDouble("speeed");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("strategy 'demo' has no parameter 'speeed'"), std::string::npos)
        << m;
    EXPECT_NE(m.find("did you mean 'speed'?"), std::string::npos) << m;
  }
  EXPECT_THROW(v.GetInt("speed"), std::invalid_argument);
  EXPECT_THROW(v.GetBool("label"), std::invalid_argument);
  EXPECT_THROW(v.GetString("guard"), std::invalid_argument);
  EXPECT_THROW(v.GetDouble("label"), std::invalid_argument);
}

TEST(ParamValuesTest, SetReplacesInPlaceOrAppends) {
  ParamValues v("demo");
  v.Set("a", 1.0);
  v.Set("b", true);
  v.Set("a", 2.0);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v.entries()[0].first, "a");
  EXPECT_EQ(v.GetDouble("a"), 2.0);
}

TEST(FormatTest, ValuesFormatShortestAndParseBack) {
  const ParamTable& t = TestTable();
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(2.0), "2");
  EXPECT_EQ(FormatDouble(1e-5), "1e-05");
  EXPECT_EQ(FormatParamValue(*t.Find("guard"), true), "true");
  EXPECT_EQ(FormatParamValue(*t.Find("interval"), std::int64_t{42}), "42");
  EXPECT_EQ(FormatParamValue(*t.Find("label"), std::string("two words")),
            "\"two words\"");
  EXPECT_EQ(FormatParamValue(*t.Find("inner"), std::string("chaser(x=1)")),
            "chaser(x=1)");
  // Every double survives text and back exactly.
  for (double x : {0.30000000000000004, 1.0 / 3.0, 2.9, 0.1 + 0.2, 1.5}) {
    const ParamValue back = ParseParamValue("demo", *t.Find("speed"), FormatDouble(x));
    EXPECT_EQ(std::get<double>(back), x) << FormatDouble(x);
  }
  EXPECT_EQ(DescribeAllowed(*t.Find("inner")), "a strategy spec");
  EXPECT_STREQ(ParamTypeName(ParamType::kStrategy), "strategy");
  EXPECT_STREQ(ScaleName(Scale::kLog), "log");
}

TEST(SuggestTest, EditDistanceAndClosestMatch) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("abc", ""), 3u);
  EXPECT_EQ(EditDistance("flaw", "lawn"), 2u);
  const std::vector<std::string> names{"chaser", "idle", "principle", "random", "wall"};
  EXPECT_EQ(ClosestMatch("chasr", names), "chaser");
  EXPECT_EQ(ClosestMatch("principal", names), "principle");
  EXPECT_EQ(ClosestMatch("wal", names), "wall");
  EXPECT_EQ(ClosestMatch("prin", names), "principle");  // a prefix
  EXPECT_EQ(ClosestMatch("xyzzy", names), "");
  EXPECT_EQ(JoinNames({}), "(none)");
  EXPECT_EQ(JoinNames({"a", "b"}), "a, b");
}

}  // namespace
}  // namespace pitchlab
