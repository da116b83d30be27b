// The metric table (experiments/metrics/team_metrics.h): one entry per key, values from
// scripted statistics, the paper's figures, and the same values behind every summary.
#include "experiments/metrics/team_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "experiments/metrics/team_stats_json.h"
#include "experiments/run/stream/game_stream.h"
#include "experiments/tournament/encounter_stats.h"
#include "experiments/tournament/series_summary.h"
#include "tests/engine/team_stats_test_util.h"

namespace pitchlab {
namespace {

TeamStats Stats(int goals, int passes, double possession) {
  TeamStats s;
  s.goals = goals;
  s.passes = passes;
  s.possession = possession;
  s.stalemates = 2;
  s.fouls[static_cast<int>(FoulKind::kGoalkeeperCharge)] = 3;
  s.mode_share = {{"attack", 0.75}, {"defense", 0.25}, {"", 0.0}};
  return s;
}

double Value(const std::vector<std::pair<std::string, double>>& v,
             const std::string& key) {
  for (const auto& [k, x] : v) {
    if (k == key) return x;
  }
  ADD_FAILURE() << "no metric " << key;
  return 0;
}

TEST(TeamMetrics, EveryKeyOnceAndEveryEntryDescribed) {
  std::set<std::string> keys;
  for (const TeamMetric& m : TeamMetrics()) {
    EXPECT_TRUE(keys.insert(m.key).second) << m.key << " declared twice";
    EXPECT_FALSE(m.label.empty()) << m.key;
    EXPECT_FALSE(m.unit.empty()) << m.key;
    EXPECT_FALSE(m.definition.empty()) << m.key;
    EXPECT_NE(m.value, nullptr) << m.key;
  }
  // One entry per foul kind.
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    EXPECT_TRUE(
        keys.count(std::string("fouls.") + FoulKindName(static_cast<FoulKind>(k))));
  }
  // The paper's figures (Tables 2-4) hang on the metrics they belong to.
  EXPECT_EQ(*FindTeamMetric("goals")->paper_home, 3.0);
  EXPECT_EQ(*FindTeamMetric("possession_pct")->paper_away, 27.7);
  EXPECT_EQ(*FindTeamMetric("mode.defense_pct")->paper_home, 44.0);
  EXPECT_FALSE(FindTeamMetric("shots")->paper_home.has_value());
  // An undeclared mode gets a generic entry; an unknown key none.
  EXPECT_EQ(FindTeamMetric("mode.chase_pct")->mode, "chase");
  EXPECT_FALSE(FindTeamMetric("goalz").has_value());
}

TEST(TeamMetrics, ValuesOfOneGame) {
  const TeamStats a = Stats(3, 4, 0.6), b = Stats(1, 0, 0.4);
  const auto v = TeamMetricValues(a, b);
  EXPECT_EQ(Value(v, "wins_pct"), 100.0);
  EXPECT_EQ(Value(TeamMetricValues(b, a), "wins_pct"), 0.0);
  EXPECT_EQ(Value(v, "goals"), 3.0);
  EXPECT_EQ(Value(v, "fouls_total"), 3.0);
  EXPECT_EQ(Value(v, "fouls.goalkeeper_charge"), 3.0);
  EXPECT_EQ(Value(v, "fouls_and_stalemates"), 5.0);
  EXPECT_DOUBLE_EQ(Value(v, "possession_pct"), 60.0);
  EXPECT_EQ(Value(v, "mode.attack_pct"), 75.0);
  EXPECT_EQ(Value(v, "mode.defense_pct"), 25.0);
  for (const auto& [k, x] : v)
    EXPECT_NE(k, "mode._pct") << "unlabelled ticks are no mode";
  // Report order: the table's, modes last.
  EXPECT_EQ(v.front().first, "wins_pct");
  EXPECT_EQ(v.back().first, "mode.defense_pct");
}

// Every count statistic of the table (engine/team_stat_fields.h) is a per-game metric
// with its row's key, label, unit and definition, in the table's order; the metrics
// derived from the statistics keep their places.
TEST(TeamMetrics, EveryCountStatisticIsAMetricInTableOrder) {
  const TeamStats own = testing::EveryStatNonZero(1),
                  other = testing::EveryStatNonZero(2);
  std::vector<std::string> keys;
  for (const TeamMetric& m : TeamMetrics()) keys.push_back(m.key);
  std::size_t previous = 0;
  for (const TeamStatField& f : TeamStatFields()) {
    if (!f.IsCount()) continue;
    SCOPED_TRACE(std::string(f.key));
    const auto at = std::find(keys.begin(), keys.end(), f.key);
    ASSERT_NE(at, keys.end());
    const std::size_t index = at - keys.begin();
    EXPECT_GT(index, previous) << "out of the table's order";
    previous = index;
    const TeamMetric& m = TeamMetrics()[index];
    EXPECT_EQ(m.label, f.label);
    EXPECT_EQ(m.unit, f.unit);
    EXPECT_EQ(m.definition, f.definition);
    EXPECT_EQ(m.Of(own, other), f.CountOf(own));
    EXPECT_EQ(Value(TeamMetricValues(own, other), m.key), f.CountOf(own));
  }
  // The documented report order (team_metrics.h), a statistic added later anywhere.
  std::vector<std::string> documented = {"wins_pct", "goals", "own_goals",
                                         "disallowed_goals", "fouls_total"};
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    documented.push_back(std::string("fouls.") + FoulKindName(static_cast<FoulKind>(k)));
  }
  for (const char* key : {"stalemates", "fouls_and_stalemates", "possession_pct",
                          "passes", "shots", "mode.defense_pct", "mode.attack_pct"}) {
    documented.emplace_back(key);
  }
  std::size_t next = 0;
  for (const std::string& key : keys) {
    if (next < documented.size() && key == documented[next]) ++next;
  }
  EXPECT_EQ(next, documented.size())
      << "'" << documented[std::min(next, documented.size() - 1)]
      << "' is missing or out of order";
  EXPECT_EQ(keys.back(), "mode.attack_pct");
  EXPECT_DOUBLE_EQ(FindTeamMetric("possession_pct")->Of(own, other),
                   100.0 * own.possession);
}

// The paper's figures are attached by key: to these metrics, each with its 10 games.
TEST(TeamMetrics, ThePaperFiguresHangOnTheirMetrics) {
  std::vector<std::string> with_figures;
  for (const TeamMetric& m : TeamMetrics()) {
    if (!m.paper_home) continue;
    with_figures.push_back(m.key);
    EXPECT_EQ(m.paper_home_games.size(), 10u) << m.key;
    EXPECT_EQ(m.paper_away_games.size(), m.paper_away ? 10u : 0u) << m.key;
  }
  EXPECT_EQ(with_figures, (std::vector<std::string>{
                              "wins_pct", "goals", "own_goals", "disallowed_goals",
                              "fouls_and_stalemates", "possession_pct", "passes",
                              "mode.defense_pct", "mode.attack_pct"}));
  EXPECT_EQ(FindTeamMetric("mode.attack_pct")->label, "time in attack tactic (%)");
  EXPECT_EQ(FindTeamMetric("mode.chase_pct")->label, "time in mode 'chase' (%)");
}

// The match table (series_summary) and the run summaries (encounter_stats) report the
// same metrics under the same keys.
TEST(TeamMetrics, SeriesAndEncounterSummariesUseTheTable) {
  const GameStats g = {Stats(2, 1, 0.5), Stats(2, 3, 0.5)};
  const SeriesSummary s = Summarize({g, g});
  EncounterStats enc;
  MatchResult r;
  r.score = {2, 2};
  r.stats.team = {g[0], g[1]};
  Job job;
  job.home = job.away = MakeEntrant("idle");
  for (int side = 0; side < 2; ++side) {
    job.index = side;
    job.side = side;
    enc.Add(job, GameJson(job, r));
  }
  ASSERT_EQ(s.a.size(), enc.StatNames(0).size());
  for (std::size_t i = 0; i < s.a.size(); ++i)
    EXPECT_EQ(s.a[i].name, enc.StatNames(0)[i]);
}

// The definitions a run used are named in its outputs: the metric's definition text
// and the stats_definitions JSON follow StatsConfig.
TEST(TeamMetrics, DefinitionsFollowTheChosenRules) {
  StatsConfig c;
  const TeamMetric passes = *FindTeamMetric("passes");
  EXPECT_NE(MetricDefinition(passes, c).find("'control'"), std::string::npos);
  c.passes = PassDefinition::kTouch;
  c.stalemates = StalemateAttribution::kNobody;
  c.possession = PossessionDefinition::kNearestTeam;
  EXPECT_NE(MetricDefinition(passes, c).find("'touch'"), std::string::npos);
  EXPECT_NE(MetricDefinition(*FindTeamMetric("fouls_and_stalemates"), c).find("'nobody'"),
            std::string::npos);
  EXPECT_EQ(MetricDefinition(*FindTeamMetric("goals"), c),
            FindTeamMetric("goals")->definition);
  const nlohmann::ordered_json j = StatsDefinitionsJson(c);
  EXPECT_EQ(j["possession"]["rule"], "nearest_team");
  EXPECT_EQ(j["passes"]["rule"], "touch");
  EXPECT_EQ(j["stalemates"]["rule"], "nobody");
  EXPECT_NE(StatsDefinitionsMarkdown(c).find("passes 'touch'"), std::string::npos);
}

}  // namespace
}  // namespace pitchlab
