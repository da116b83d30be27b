// StatsRecorder's input checks (engine/match_stats.h): its StatsConfig and the
// TickFacts it observes.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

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

TEST(MatchStatsConfig, FactsWithoutAWorldAreRejected) {
  StatsRecorder recorder({}, {});
  TickFacts facts;  // world and field are null
  EXPECT_THROW(recorder.Observe(facts, std::nullopt, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
