// The statistics JSON of a game (experiments/metrics/team_stats_json.h), driven by the
// table of statistics (engine/team_stat_fields.h): its keys in table order, the way
// back, older streams without a foul kind, and a validator that names what is wrong.
#include "experiments/metrics/team_stats_json.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/team_stat_fields.h"
#include "tests/engine/team_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::EveryStatNonZero;

TEST(TeamStatsJson, OneKeyPerStatisticInTableOrder) {
  const nlohmann::ordered_json j = TeamStatsJson(EveryStatNonZero());
  std::vector<std::string> keys, table;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  for (const TeamStatField& f : TeamStatFields()) table.emplace_back(f.key);
  EXPECT_EQ(keys, table);
  // The counts by kind: every FoulKind but kNone, in FoulKind order.
  std::vector<std::string> kinds, expected;
  for (const auto& [kind, n] : j.at("fouls").items()) kinds.push_back(kind);
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    expected.emplace_back(FoulKindName(static_cast<FoulKind>(k)));
  }
  EXPECT_EQ(kinds, expected);
  EXPECT_EQ(j.at("fouls_total"), EveryStatNonZero().TotalFouls());
}

TEST(TeamStatsJson, EveryStatisticComesBack) {
  const TeamStats s = EveryStatNonZero();
  EXPECT_EQ(TeamStatsFromJson(TeamStatsJson(s)), s);
  // Through the text of a game line too: doubles come back bit for bit.
  EXPECT_EQ(TeamStatsFromJson(nlohmann::json::parse(TeamStatsJson(s).dump())), s);
  EXPECT_EQ(TeamStatsJsonError(TeamStatsJson(s)), "");
}

// A stream written before a foul kind existed has no key for it: it was never called.
TEST(TeamStatsJson, AFoulKindAbsentFromAnOlderStreamCountsZero) {
  const TeamStats s = EveryStatNonZero();
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const std::string kind = FoulKindName(static_cast<FoulKind>(k));
    SCOPED_TRACE(kind);
    nlohmann::json j = TeamStatsJson(s);
    j["fouls"].erase(kind);
    j["fouls_total"] = s.TotalFouls() - s.fouls[k];
    EXPECT_EQ(TeamStatsJsonError(j), "");
    TeamStats expected = s;
    expected.fouls[k] = 0;
    EXPECT_EQ(TeamStatsFromJson(j), expected);
  }
}

TEST(TeamStatsJson, ReadingNamesAMissingStatistic) {
  for (const TeamStatField& f : TeamStatFields()) {
    if (f.type == TeamStatType::kFoulTotal) continue;  // derived: not read
    const std::string key(f.key);
    nlohmann::json j = TeamStatsJson(EveryStatNonZero());
    j.erase(key);
    try {
      TeamStatsFromJson(j);
      ADD_FAILURE() << "no error without '" << key << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "team statistics: missing key '" + key + "'");
    }
  }
}

// One wrong value per statistic (and each statistic missing): the validator's message
// names it.
TEST(TeamStatsJsonError, NamesEachStatisticWhenItIsWrong) {
  for (const TeamStatField& f : TeamStatFields()) {
    const std::string key(f.key);
    SCOPED_TRACE(key);
    const nlohmann::json good = TeamStatsJson(EveryStatNonZero());
    nlohmann::json bad = good;
    std::string expected;
    switch (f.type) {
      case TeamStatType::kCount:
        bad[key] = -1;
        expected = "'" + key + "' must be an integer in [0, 1000000000], got -1";
        break;
      case TeamStatType::kShare:
        bad[key] = 1.5;
        expected = "'" + key + "' must be a number in [0, 1], got 1.5";
        break;
      case TeamStatType::kFoulCounts:
        bad[key]["pushing_the_goalkeeper"] = 1;  // an unknown kind is ignored ...
        bad[key][FoulKindName(FoulKind::kGoalkeeperCharge)] = 0.5;  // ... a bad count not
        expected = "'" + key + "': 'goalkeeper_charge' must be an integer in [0, " +
                   "1000000000], got 0.5";
        break;
      case TeamStatType::kFoulTotal:
        bad[key] = good.at(key).get<int>() + 1;
        expected = "'" + key + "' is " + bad[key].dump() + " but the " +
                   std::string(f.label) + " by kind add up to " + good.at(key).dump();
        break;
      case TeamStatType::kLabelShares:
        bad[key]["x"] = -0.25;
        expected = "'" + key + ".x' must be a number in [0, 1], got -0.25";
        break;
    }
    EXPECT_EQ(TeamStatsJsonError(bad), expected);
    nlohmann::json missing = good;
    missing.erase(key);
    EXPECT_NE(TeamStatsJsonError(missing).find("'" + key + "'"), std::string::npos)
        << TeamStatsJsonError(missing);
  }
  EXPECT_EQ(TeamStatsJsonError(nlohmann::json::array()), "must be an object, got array");
}

}  // namespace
}  // namespace pitchlab
