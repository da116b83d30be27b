// The registry: listing, creation from specs, canonical and resolved specs, nesting,
// and the errors for unknown names and bad values.
#include "strategies/core/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "base/suggest.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

std::string MakeError(const std::string& spec) {
  try {
    MakeStrategy(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(RegistryTest, ListsTheBuiltInStrategiesSortedByName) {
  const auto all = RegisteredStrategies();
  std::vector<std::string> names;
  for (const StrategyInfo* info : all) {
    names.push_back(info->name);
    EXPECT_FALSE(info->summary.empty()) << info->name;
    ASSERT_NE(info->params, nullptr) << info->name;
    EXPECT_TRUE(static_cast<bool>(info->factory)) << info->name;
    EXPECT_EQ(FindStrategy(info->name), info);
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* expected :
       {"assign", "chaser", "counter", "idle", "random", "wall", "zone"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_EQ(FindStrategy("nobody"), nullptr);
}

TEST(RegistryTest, UnknownNameListsRegisteredAndSuggests) {
  const std::string m = MakeError("chasr(kick_speed=2)");
  EXPECT_TRUE(
      m.starts_with("spec 'chasr(kick_speed=2)' at column 1: unknown strategy "
                    "'chasr'; registered: "))
      << m;
  std::vector<std::string> names;
  for (const StrategyInfo* info : RegisteredStrategies()) names.push_back(info->name);
  EXPECT_TRUE(Contains(m, "registered: " + JoinNames(names) + ";")) << m;
  EXPECT_TRUE(m.ends_with("; did you mean 'chaser'?")) << m;
  EXPECT_FALSE(Contains(MakeError("qqqqqqq"), "did you mean"));
}

TEST(RegistryTest, DuplicateOrInvalidRegistrationIsALogicError) {
  const StrategyInfo* idle = FindStrategy("idle");
  ASSERT_NE(idle, nullptr);
  EXPECT_THROW(RegisterStrategy(*idle), std::logic_error);
  StrategyInfo bad = *idle;
  bad.name = "not a name";
  EXPECT_THROW(RegisterStrategy(bad), std::logic_error);
  bad.name = "no_table";
  bad.params = nullptr;
  EXPECT_THROW(RegisterStrategy(bad), std::logic_error);
}

TEST(RegistryTest, MakesStrategiesWithDefaultsAndExplicitValues) {
  auto chaser = MakeStrategy("chaser");
  EXPECT_EQ(chaser->Name(), "chaser");
  const ParamTable& table = *FindStrategy("chaser")->params;
  EXPECT_EQ(chaser->params(), table.Defaults("chaser"));

  auto tuned = MakeStrategy("chaser( kick_speed = 2.50 , keeper_line=0.1)");
  EXPECT_EQ(tuned->params().GetDouble("kick_speed"), 2.5);
  EXPECT_EQ(tuned->params().GetDouble("keeper_line"), 0.1);
  // Canonical: no spaces, declaration order, normalised numbers.
  EXPECT_EQ(tuned->Name(), "chaser(keeper_line=0.1,kick_speed=2.5)");
  EXPECT_EQ(MakeStrategy(tuned->Name())->params(), tuned->params());
  EXPECT_EQ(MakeStrategy("random()")->Name(), "random");
}

TEST(RegistryTest, ParameterErrorsNameSpecStrategyParameterAndColumn) {
  const std::string unknown = MakeError("chaser(kick_sped=2)");
  EXPECT_TRUE(
      unknown.starts_with("spec 'chaser(kick_sped=2)' at column 8: strategy "
                          "'chaser' has no parameter 'kick_sped'; allowed: params, "
                          "keeper_line, keeper_reach, wall_guard, max_speed"))
      << unknown;
  EXPECT_TRUE(unknown.ends_with("did you mean 'kick_speed'?")) << unknown;

  EXPECT_EQ(MakeError("chaser(kick_speed=fast)"),
            "spec 'chaser(kick_speed=fast)' at column 19: strategy 'chaser': parameter "
            "'kick_speed' must be a number in [0.2, 3] (m/s), got 'fast'");
  EXPECT_EQ(MakeError("chaser(kick_speed=5)"),
            "spec 'chaser(kick_speed=5)' at column 19: strategy 'chaser': parameter "
            "'kick_speed' must be a number in [0.2, 3] (m/s), got 5");
  EXPECT_EQ(MakeError("random(interval=2.5)"),
            "spec 'random(interval=2.5)' at column 17: strategy 'random': parameter "
            "'interval' must be an integer in [1, 600] (ticks), got '2.5'");
  EXPECT_TRUE(Contains(MakeError("chaser(wall_guard=yes)"), "must be true or false"));
  EXPECT_TRUE(Contains(MakeError("chaser(kick_speed=idle())"),
                       "must be a number in [0.2, 3] (m/s), got the spec 'idle'"));
  EXPECT_TRUE(MakeError("idle(x=1)").ends_with("no parameter 'x'; allowed: params"));
  EXPECT_TRUE(Contains(MakeError("idle(params=a(b=1))"), "'params' must be a file path"));
  // Syntax errors come from the parser, with its column.
  EXPECT_EQ(
      MakeError("chaser(kick_speed=)"),
      "spec 'chaser(kick_speed=)': expected a value after 'kick_speed=' at column 19");
}

TEST(RegistryTest, ResolvedSpecHoldsEveryParameterAndResolvesAgainToItself) {
  EXPECT_EQ(ResolveSpec("random"), "random(interval=30,speed_scale=1)");
  EXPECT_EQ(ResolveSpec("random(speed_scale=0.5)"),
            "random(interval=30,speed_scale=0.5)");
  EXPECT_EQ(ResolveSpec("idle()"), "idle");
  for (const StrategyInfo* info : RegisteredStrategies()) {
    // simurosot needs its library (the file is checked and hashed when resolved).
    std::string bare = info->name;
    if (bare == "simurosot") {
      if (testing::SampleTeamLibrary().empty()) continue;
      bare = "simurosot(lib=" + FormatSpecScalar(testing::SampleTeamLibrary()) + ")";
    }
    if (bare == "plugin")
      bare = "plugin(lib=" + FormatSpecScalar(PITCHLAB_EXAMPLE_PLUGIN_SO) + ")";
    const std::string resolved = ResolveSpec(bare);
    const Spec spec = ParseSpec(resolved);
    // A library's strategy has the library's table too (the resolved definition's).
    const StrategyDef def = ResolveStrategy(bare);  // holds a library's table
    const ParamTable& table = *def.info->params;
    ASSERT_EQ(spec.args.size(), table.size()) << resolved;
    for (std::size_t i = 0; i < spec.args.size(); ++i) {
      EXPECT_EQ(spec.args[i].key, table.specs()[i].name) << resolved;
    }
    EXPECT_EQ(ResolveSpec(resolved), resolved);
    EXPECT_EQ(ResolveStrategy(resolved).values, ResolveStrategy(bare).values);
  }
}

TEST(RegistryTest, NestedStrategiesAreValidatedAndResolved) {
  auto w = MakeStrategy("test_wrapper(inner=chaser( kick_speed=2.0 ),weight=0.5)");
  EXPECT_EQ(w->params().GetStrategy("inner"), "chaser(kick_speed=2)");
  EXPECT_EQ(w->Name(), "test_wrapper(inner=chaser(kick_speed=2),weight=0.5)");
  // Given as a bare name or as a quoted string, a nested spec means the same.
  EXPECT_EQ(
      MakeStrategy("test_wrapper(inner=\"chaser(kick_speed=2)\",weight=0.5)")->Name(),
      w->Name());
  EXPECT_EQ(MakeStrategy("test_wrapper(inner=random)")->params().GetStrategy("inner"),
            "random");

  const std::string resolved = ResolveSpec("test_wrapper(inner=chaser(kick_speed=2))");
  EXPECT_EQ(resolved, "test_wrapper(inner=" + ResolveSpec("chaser(kick_speed=2)") +
                          ",label=wrapped,weight=1)");
  EXPECT_EQ(ResolveSpec("test_wrapper"),
            "test_wrapper(inner=idle,label=wrapped,weight=1)");

  const std::string text = "test_wrapper(inner=chaser(kick_sped=2))";
  const std::string nested_error = MakeError(text);
  EXPECT_TRUE(nested_error.starts_with(
      "spec '" + text + "' at column " + std::to_string(text.find("kick_sped") + 1) +
      ": strategy 'chaser' has no parameter 'kick_sped'"))
      << nested_error;
  EXPECT_TRUE(Contains(MakeError("test_wrapper(inner=nobody)"),
                       "parameter 'inner': spec 'nobody' at column 1: unknown strategy"));
  EXPECT_TRUE(Contains(MakeError("test_wrapper(inner=\"chaser(x=\")"),
                       "parameter 'inner': spec 'chaser(x=': expected a value"));
}

TEST(RegistryTest, StringValuesAreQuotedInCanonicalSpecs) {
  auto w = MakeStrategy("test_wrapper(label=\"two words, one comma\")");
  EXPECT_EQ(w->params().GetString("label"), "two words, one comma");
  EXPECT_EQ(w->Name(), "test_wrapper(label=\"two words, one comma\")");
  EXPECT_EQ(MakeStrategy(w->Name())->params(), w->params());
}

TEST(RegistryTest, EveryDeclaredDefaultFormatsAndParsesBack) {
  // The optimizer and the manifests print values and read them back: every default
  // must survive that exactly, and every table must be well-formed for a search space.
  for (const StrategyInfo* info : RegisteredStrategies()) {
    std::set<std::string> seen;
    for (const ParamSpec& p : *info->params) {
      EXPECT_TRUE(seen.insert(p.name).second) << info->name << "." << p.name;
      // Printed into a spec, parsed back as a spec argument, then typed.
      const std::string text = "s(x=" + FormatParamValue(p, p.default_value) + ")";
      const Spec parsed = ParseSpec(text);
      if (parsed.args[0].nested) {
        EXPECT_EQ(parsed.args[0].nested->ToString(),
                  std::get<std::string>(p.default_value));
        continue;
      }
      const ParamValue back = ParseParamValue(info->name, p, parsed.args[0].text);
      if (p.type == ParamType::kDouble) {
        EXPECT_EQ(std::get<double>(back), std::get<double>(p.default_value))
            << info->name << "." << p.name;
      } else {
        EXPECT_EQ(back, p.default_value) << info->name << "." << p.name;
      }
      EXPECT_FALSE(p.help.empty()) << info->name << "." << p.name;
      if (p.tunable && p.IsNumber()) {
        EXPECT_LT(p.min, p.max) << info->name << "." << p.name;
      }
    }
  }
}

}  // namespace
}  // namespace pitchlab
