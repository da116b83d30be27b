// The conformance kit, part two: every registered strategy plays a whole seeded match
// (a short one) against `chaser`, at home and away. Every command it returns in that
// match must be finite and within the wheel-speed limit of the view it was given, with
// valid labels; the same match played again with the same seed must end with the same
// hash (a reset restores everything), and on the same seed it must not crash whatever
// side it plays. Under both referee profiles (laws and fira: other restarts, other
// game states the team must answer).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/match.h"
#include "strategies/core/audited_team.h"
#include "strategies/core/registry.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

std::string SpecFor(const std::string& name) {
  if (name == "plugin")
    return "plugin(lib=" + FormatSpecScalar(PITCHLAB_EXAMPLE_PLUGIN_SO) + ")";
  if (name != "simurosot") return name;
  const std::string lib = testing::SampleTeamLibrary();
  return lib.empty() ? "" : "simurosot(lib=" + FormatSpecScalar(lib) + ")";
}

class ConformanceMatchTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ConformanceMatchTest, WholeSeededMatchIsWithinLimitsAndReproducible) {
  const std::string spec = SpecFor(GetParam());
  if (spec.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  for (const RefereeProfile profile : {RefereeProfile::kLaws, RefereeProfile::kFira}) {
    MatchConfig config;
    config.half_duration = 20.0;  // a whole match: kick-off, half time, both halves
    config.referee.profile = profile;
    const std::string where = RefereeProfileNames()[static_cast<int>(profile)];
    for (const bool home : {true, false}) {
      std::uint64_t first_hash = 0;
      for (int run = 0; run < 2; ++run) {
        AuditedTeam audited(MakeStrategy(spec));
        std::unique_ptr<Strategy> opponent = MakeStrategy("chaser");
        Team& h = home ? static_cast<Team&>(audited) : *opponent;
        Team& a = home ? static_cast<Team&>(*opponent) : audited;
        Match match(config, h, a, 77);
        const MatchResult r = match.Run();
        EXPECT_EQ(audited.violations(), 0)
            << spec << (home ? " at home" : " away") << " (" << where
            << "): " << audited.first_violation();
        // 2 x 20 s at 60 Hz, every tick answered (restarts included).
        EXPECT_EQ(audited.ticks(), r.stats.ticks) << spec;
        EXPECT_EQ(r.stats.ticks, 2 * 20 * 60) << spec;
        if (run == 0) {
          first_hash = r.hash;
        } else {
          EXPECT_EQ(r.hash, first_hash)
              << spec << " (" << where << "): the same seed played a different match";
        }
      }
    }
  }
}

std::vector<std::string> AllStrategyNames() {
  std::vector<std::string> names;
  for (const StrategyInfo* info : RegisteredStrategies()) names.push_back(info->name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredStrategy, ConformanceMatchTest,
                         ::testing::ValuesIn(AllStrategyNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace pitchlab
