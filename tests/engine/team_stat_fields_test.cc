// The table of per-team statistics (engine/team_stat_fields.h): the documented keys in
// their order, every row described and holding the member of its type, every statistic
// defined in match_stats.h's header comment, and counts read from their members.
#include "engine/team_stat_fields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "tests/engine/team_stats_test_util.h"

namespace pitchlab {
namespace {

std::vector<std::string> Keys() {
  std::vector<std::string> keys;
  for (const TeamStatField& f : TeamStatFields()) keys.emplace_back(f.key);
  return keys;
}

// The keys scripts rely on (experiments/metrics/team_stats_json.h), in their documented
// order. A statistic may be added anywhere; these stay, in this order.
TEST(TeamStatFields, TheDocumentedKeysInTheirOrder) {
  const std::vector<std::string> documented = {
      "goals",       "own_goals",  "disallowed_goals", "fouls",
      "fouls_total", "stalemates", "possession",       "passes",
      "shots",       "mode_share", "role_share"};
  const std::vector<std::string> keys = Keys();
  std::size_t next = 0;
  for (const std::string& key : keys) {
    if (next < documented.size() && key == documented[next]) ++next;
  }
  EXPECT_EQ(next, documented.size())
      << "'" << (next < documented.size() ? documented[next] : "")
      << "' is missing or out of order";
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size())
      << "a key is declared twice";
}

TEST(TeamStatFields, EveryRowIsDescribedAndHoldsTheMemberOfItsType) {
  for (const TeamStatField& f : TeamStatFields()) {
    SCOPED_TRACE(std::string(f.key));
    EXPECT_FALSE(f.label.empty());
    EXPECT_FALSE(f.unit.empty());
    EXPECT_FALSE(f.definition.empty());
    const bool count = f.type == TeamStatType::kCount;
    const bool share = f.type == TeamStatType::kShare;
    const bool fouls =
        f.type == TeamStatType::kFoulCounts || f.type == TeamStatType::kFoulTotal;
    const bool shares = f.type == TeamStatType::kLabelShares;
    EXPECT_EQ(f.count != nullptr, count);
    EXPECT_EQ(f.share != nullptr, share);
    EXPECT_EQ(f.fouls != nullptr, fouls);
    EXPECT_EQ(f.shares != nullptr, shares);
    EXPECT_EQ(f.IsCount(), count || f.type == TeamStatType::kFoulTotal);
    if (f.IsCount()) {
      EXPECT_EQ(f.unit, "per game");  // a count is per game
    }
    EXPECT_EQ(FindTeamStatField(f.key), &f);
  }
  EXPECT_EQ(FindTeamStatField("fouls_totl"), nullptr);
}

// A total is derived from counts that the table also lists, before it (the JSON and
// its validator meet the counts first).
TEST(TeamStatFields, ATotalFollowsTheCountsItSums) {
  std::vector<FoulCounts TeamStats::*> seen;
  for (const TeamStatField& f : TeamStatFields()) {
    if (f.type == TeamStatType::kFoulCounts) seen.push_back(f.fouls);
    if (f.type == TeamStatType::kFoulTotal) {
      EXPECT_NE(std::find(seen.begin(), seen.end(), f.fouls), seen.end()) << f.key;
    }
  }
}

// match_stats.h's header comment stays the authority: every statistic is defined
// there, at the start of a line ("//  passes  ...", "//  fouls[k]  ...").
TEST(TeamStatFields, EveryStatisticIsDefinedInMatchStatsHeader) {
  std::ifstream in(std::string(PITCHLAB_SOURCE_DIR) + "/engine/match_stats.h");
  ASSERT_TRUE(in) << "engine/match_stats.h not found";
  // No <regex>: GCC 12 warns falsely inside it, and the sanitizer build uses -Werror.
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) {
    lines.push_back(line);
  }
  for (const TeamStatField& f : TeamStatFields()) {
    const std::string start = "//  " + std::string(f.key);
    const bool defined =
        std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
          return l.rfind(start, 0) == 0 && l.size() > start.size() &&
                 (l[start.size()] == ' ' || l[start.size()] == '[');
        });
    EXPECT_TRUE(defined)
        << "'" << f.key
        << "' is not defined in the header comment of engine/match_stats.h";
  }
}

TEST(TeamStatFields, ACountIsItsMemberAndATotalTheSumOfItsCounts) {
  const TeamStats s = testing::EveryStatNonZero();
  for (const TeamStatField& f : TeamStatFields()) {
    SCOPED_TRACE(std::string(f.key));
    if (f.type == TeamStatType::kCount) {
      EXPECT_EQ(f.CountOf(s), s.*f.count);
    }
    if (f.type == TeamStatType::kFoulTotal) {
      EXPECT_EQ(f.CountOf(s), s.TotalFouls());
      EXPECT_GT(f.CountOf(s), 0);
    }
  }
  EXPECT_EQ(FindTeamStatField("goals")->CountOf(s), s.goals);
  EXPECT_EQ(FindTeamStatField("fouls_total")->CountOf(s), s.TotalFouls());
}

// The fixture of the other tests sets every statistic (each one differs from a
// TeamStats with only that statistic cleared).
TEST(TeamStatFields, TheTestStatisticsSetEveryStatistic) {
  const TeamStats s = testing::EveryStatNonZero();
  for (const TeamStatField& f : TeamStatFields()) {
    SCOPED_TRACE(std::string(f.key));
    TeamStats cleared = s;
    switch (f.type) {
      case TeamStatType::kCount:
        cleared.*f.count = 0;
        break;
      case TeamStatType::kShare:
        cleared.*f.share = 0.0;
        break;
      case TeamStatType::kFoulCounts:
      case TeamStatType::kFoulTotal:
        cleared.*f.fouls = {};
        break;
      case TeamStatType::kLabelShares:
        (cleared.*f.shares).clear();
        break;
    }
    EXPECT_NE(cleared, s);
  }
  EXPECT_NE(testing::EveryStatNonZero(1), testing::EveryStatNonZero(2));
}

}  // namespace
}  // namespace pitchlab
