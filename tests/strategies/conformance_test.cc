// The conformance kit: every registered strategy, created with its defaults, must
// return finite commands within the view's wheel-speed limit, valid labels, and the
// same commands again after a reset with the same seed. A new strategy gets these
// tests by registering itself.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "strategies/core/registry.h"
#include "tests/strategies/foreign/simurosot_test_util.h"
#include "tests/strategies/test_views.h"

namespace pitchlab {
namespace {

// The spec to test `name` by: its bare name (it must work with its defaults), except
// for strategies that need arguments; "" skips one, with `reason` set.
std::string ConformanceSpec(const std::string& name, std::string* reason) {
  if (name == "simurosot") {
    const std::string lib = testing::SampleTeamLibrary();
    if (lib.empty()) {
      *reason = testing::kNoSampleMessage;
      return "";
    }
    return "simurosot(lib=" + FormatSpecScalar(lib) + ")";
  }
  if (name == "plugin")
    return "plugin(lib=" + FormatSpecScalar(PITCHLAB_EXAMPLE_PLUGIN_SO) + ")";
  return name;
}

std::vector<TeamCommand> Play(Strategy& s, std::uint64_t seed,
                              const std::vector<TeamView>& views) {
  s.Reset(seed);
  std::vector<TeamCommand> out;
  out.reserve(views.size());
  for (const TeamView& v : views) out.push_back(s.Decide(v));
  return out;
}

bool SameCommands(const std::vector<TeamCommand>& a, const std::vector<TeamCommand>& b,
                  std::string* where) {
  if (a.size() != b.size()) return false;
  for (std::size_t t = 0; t < a.size(); ++t) {
    if (a[t].mode != b[t].mode || a[t].roles != b[t].roles) {
      *where = "labels at tick " + std::to_string(t);
      return false;
    }
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      // Bitwise: determinism means identical, not close.
      if (std::bit_cast<std::uint64_t>(a[t].wheels[i].left) !=
              std::bit_cast<std::uint64_t>(b[t].wheels[i].left) ||
          std::bit_cast<std::uint64_t>(a[t].wheels[i].right) !=
              std::bit_cast<std::uint64_t>(b[t].wheels[i].right)) {
        *where = "robot " + std::to_string(i) + " at tick " + std::to_string(t);
        return false;
      }
    }
  }
  return true;
}

class ConformanceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ConformanceTest, CommandsAreFiniteBoundedLabelledAndReproducible) {
  const StrategyInfo* info = FindStrategy(GetParam());
  ASSERT_NE(info, nullptr);
  std::string reason;
  const std::string spec = ConformanceSpec(info->name, &reason);
  if (spec.empty()) GTEST_SKIP() << reason;
  std::unique_ptr<Strategy> s = MakeStrategy(spec);
  EXPECT_EQ(s->Name(), spec);
  EXPECT_EQ(s->params(), ResolveStrategy(spec).values);
  const LabelSet labels = s->Labels();

  for (const double max_wheel_speed : {2.9, 1.0}) {
    const std::vector<TeamView> views = test::SyntheticViews(2024, 600, max_wheel_speed);
    const std::vector<TeamCommand> first = Play(*s, 11, views);
    for (std::size_t t = 0; t < first.size(); ++t) {
      const TeamCommand& c = first[t];
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        for (const double w : {c.wheels[i].left, c.wheels[i].right}) {
          ASSERT_TRUE(std::isfinite(w)) << spec << " robot " << i << " tick " << t;
          ASSERT_LE(std::abs(w), max_wheel_speed)
              << spec << " robot " << i << " tick " << t;
        }
        ASSERT_TRUE(c.roles[i] == kNoLabel || c.roles[i] < labels.roles.size())
            << spec << " role " << int(c.roles[i]) << " robot " << i << " tick " << t;
      }
      ASSERT_TRUE(c.mode == kNoLabel || c.mode < labels.modes.size())
          << spec << " mode " << int(c.mode) << " tick " << t;
    }
    std::string where;
    EXPECT_TRUE(SameCommands(first, Play(*s, 11, views), &where))
        << spec << ": a reset with the same seed changed " << where;
    // A fresh instance plays the same too: no hidden global state.
    EXPECT_TRUE(SameCommands(first, Play(*MakeStrategy(spec), 11, views), &where))
        << spec << ": a new instance differs at " << where;
  }
}

std::vector<std::string> AllStrategies() {
  std::vector<std::string> names;
  for (const StrategyInfo* info : RegisteredStrategies()) names.push_back(info->name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredStrategy, ConformanceTest,
                         ::testing::ValuesIn(AllStrategies()),
                         [](const auto& info) { return info.param; });

TEST(ConformanceKitTest, SeedsMatterForRandomisedStrategies) {
  // The kit's reproducibility check could pass vacuously if seeds were ignored.
  auto s = MakeStrategy("random");
  const auto views = test::SyntheticViews(5, 60);
  std::string where;
  EXPECT_FALSE(SameCommands(Play(*s, 1, views), Play(*s, 2, views), &where));
}

}  // namespace
}  // namespace pitchlab
