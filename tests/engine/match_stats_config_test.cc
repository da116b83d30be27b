// StatsRecorder's input checks (engine/match_stats.h): its StatsConfig and the
// TickFacts it observes.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/match_config_fields.h"
#include "engine/match_config_json.h"
#include "engine/match_stats.h"

namespace pitchlab {
namespace {

TEST(MatchStatsConfig, NegativeOrNonFiniteValuesAreRejectedByName) {
  StatsConfig config;
  config.min_pass_distance = -0.1;
  try {
    StatsRecorder recorder(config, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_pass_distance"), std::string::npos);
  }
  config = {};
  config.control_distance = std::nan("");
  EXPECT_THROW({ StatsRecorder recorder(config, {}); }, std::invalid_argument);
}

TEST(MatchStatsConfig, ARuleOutsideItsEnumIsRejectedByName) {
  StatsConfig config;
  config.passes = static_cast<PassDefinition>(7);
  try {
    StatsRecorder recorder(config, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("passes = 7"), std::string::npos) << m;
    EXPECT_NE(m.find("control, touch"), std::string::npos) << m;
  }
}

// The definitions are match conditions, set by name.
TEST(MatchStatsConfig, DefinitionsAreSetByNameAndBadNamesAreRefusedNamingTheField) {
  MatchConfig c;
  EXPECT_EQ(c.stats.possession, PossessionDefinition::kControl);
  EXPECT_EQ(c.stats.passes, PassDefinition::kControl);
  EXPECT_EQ(c.stats.stalemates, StalemateAttribution::kPinning);
  SetMatchField(c, "stats.possession", "nearest_team");
  SetMatchField(c, "stats.passes", "touch");
  SetMatchField(c, "stats.stalemates", "nobody");
  EXPECT_EQ(c.stats.possession, PossessionDefinition::kNearestTeam);
  EXPECT_EQ(c.stats.passes, PassDefinition::kTouch);
  EXPECT_EQ(c.stats.stalemates, StalemateAttribution::kNobody);
  const MatchConfig back = MatchConfigFromJson(MatchConfigJson(c));
  EXPECT_TRUE(back == c);
  try {
    SetMatchField(c, "stats.possession", "nearest");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const char* part :
         {"'stats.possession'", "'nearest'", "control, last_touch, nearest_team",
          "did you mean 'nearest_team'"}) {
      EXPECT_NE(m.find(part), std::string::npos) << m << " lacks " << part;
    }
  }
  EXPECT_THROW(MatchConfigFromJson(R"({"stats":{"stalemates":1}})"),
               std::invalid_argument);
  try {
    ParseMatchAssignment("stats.stalemates=halves");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pinning, half, nobody"), std::string::npos) << m;
  }
  EXPECT_THROW(ParsePassDefinition("pass"), std::invalid_argument);
  EXPECT_EQ(ParseStalemateAttribution("half"), StalemateAttribution::kHalf);
}

TEST(MatchStatsConfig, FactsWithoutAWorldAreRejected) {
  StatsRecorder recorder({}, {});
  TickFacts facts;  // world and field are null
  EXPECT_THROW(recorder.Observe(facts, std::nullopt, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
