// The paper comparison: metrics computed from scripted game statistics, the paper's
// numbers, intervals, and the pairing rule.
#include "experiments/paper/paper_tables.h"

#include <gtest/gtest.h>

#include "experiments/metrics/team_stats_json.h"

namespace pitchlab {
namespace {

GameStats Game(int home_goals, int away_goals, int home_passes, double home_possession,
               double defense_share) {
  GameStats g;
  g[0].goals = home_goals;
  g[1].goals = away_goals;
  g[0].passes = home_passes;
  g[0].possession = home_possession;
  g[1].possession = 1.0 - home_possession;
  g[0].fouls[static_cast<int>(FoulKind::kGoalkeeperCharge)] = 1;
  g[1].stalemates = 3;
  g[1].own_goals = 1;
  g[0].mode_share = {{"defense", defense_share}, {"attack", 1.0 - defense_share}};
  return g;
}

const PaperRow& Row(const std::vector<PaperRow>& rows, const std::string& metric) {
  for (const PaperRow& r : rows) {
    if (r.metric.key == metric) return r;
  }
  throw std::runtime_error("no row " + metric);
}

TEST(PaperTables, MeansIntervalsAndPaperValues) {
  const std::vector<GameStats> games = {Game(3, 1, 4, 0.7, 0.4), Game(1, 1, 6, 0.5, 0.6),
                                        Game(0, 2, 2, 0.3, 0.5)};
  const std::vector<PaperRow> rows = PaperRowsOfGames(games);
  const PaperRow& wins = Row(rows, "wins_pct");
  EXPECT_NEAR(wins.a->mean, 100.0 / 3, 1e-9);  // one win of three
  EXPECT_NEAR(wins.b->mean, 100.0 / 3, 1e-9);  // one loss, one draw for home
  EXPECT_EQ(*wins.metric.paper_home, 100.0);
  const PaperRow& goals = Row(rows, "goals");
  EXPECT_NEAR(goals.a->mean, 4.0 / 3, 1e-12);
  EXPECT_EQ(goals.a->n, 3);
  EXPECT_LT(goals.a->ci95.lo, goals.a->mean);
  EXPECT_GT(goals.a->ci95.hi, goals.a->mean);
  EXPECT_EQ(*goals.metric.paper_home, 3.0);
  EXPECT_EQ(*goals.metric.paper_away, 1.0);
  EXPECT_NEAR(Row(rows, "passes").a->mean, 4.0, 1e-12);
  EXPECT_NEAR(Row(rows, "possession_pct").a->mean, 50.0, 1e-9);
  EXPECT_EQ(*Row(rows, "possession_pct").metric.paper_home, 72.3);
  // Fouls and stalemates add up: home 1 foul, away 3 stalemates, per game.
  EXPECT_NEAR(Row(rows, "fouls_and_stalemates").a->mean, 1.0, 1e-12);
  EXPECT_NEAR(Row(rows, "fouls_and_stalemates").b->mean, 3.0, 1e-12);
  EXPECT_NEAR(Row(rows, "own_goals").b->mean, 1.0, 1e-12);
  // Tactic time: only the home team reports modes.
  const PaperRow& defense = Row(rows, "mode.defense_pct");
  EXPECT_NEAR(defense.a->mean, 50.0, 1e-9);
  EXPECT_FALSE(defense.b.has_value());
  EXPECT_EQ(*defense.metric.paper_home, 44.0);
  EXPECT_FALSE(defense.metric.paper_away.has_value());
}

TEST(PaperTables, TeamsWithoutModesHaveNoTacticRows) {
  GameStats g;
  g[0].goals = 1;
  const std::vector<PaperRow> rows = PaperRowsOfGames({g});
  for (const PaperRow& r : rows) {
    if (!r.metric.mode.empty()) {
      EXPECT_FALSE(r.a.has_value()) << r.metric.key;
      EXPECT_FALSE(r.b.has_value()) << r.metric.key;
    }
  }
}

TEST(PaperTables, JsonAndTables) {
  const std::vector<PaperRow> rows = PaperRowsOfGames({Game(2, 0, 5, 0.6, 0.3)});
  const nlohmann::ordered_json j = PaperTableJson(rows);
  EXPECT_EQ(j["goals"]["a"]["mean"], 2.0);
  EXPECT_TRUE(j["goals"]["a"]["ci95"][0].is_null());  // one game: no interval
  EXPECT_EQ(j["goals"]["paper"][0], 3.0);
  EXPECT_TRUE(j["mode.defense_pct"]["paper"][1].is_null());
  EXPECT_TRUE(j["mode.defense_pct"]["b"].is_null());
  const std::string table = PaperTableText(rows, "ours H", "ours A");
  EXPECT_NE(table.find("ball possession (%)"), std::string::npos);
  EXPECT_NE(table.find("72.3"), std::string::npos);
  const std::string md = PaperTableMarkdown(rows, "principle", "simurosot_default");
  EXPECT_EQ(md.rfind("| per game |", 0), 0u);
  EXPECT_NE(md.find("| successful passes | 4.8 | 5.00 |"), std::string::npos) << md;
}

// Both sources give the same rows: from games, and from an encounter's statistics.
TEST(PaperTables, EncounterRowsCarryTheSameMetricsAndPaperFigures) {
  nlohmann::ordered_json enc;
  enc["stats"]["a"]["goals"] = {{"mean", 2.5}, {"ci95", {2.0, 3.0}}};
  enc["stats"]["b"]["goals"] = {{"mean", 0.5}, {"ci95", {0.0, 1.0}}};
  const std::vector<PaperRow> from_enc = PaperRowsOfEncounter(enc);
  const std::vector<PaperRow> from_games = PaperRowsOfGames({Game(1, 0, 1, 0.5, 0.5)});
  ASSERT_EQ(from_enc.size(), from_games.size());
  for (std::size_t i = 0; i < from_enc.size(); ++i) {
    EXPECT_EQ(from_enc[i].metric.key, from_games[i].metric.key);
  }
  const std::string md = PaperTableMarkdown(from_enc, "home", "default team");
  EXPECT_NE(
      md.find("| goals scored | 3.0 | 2.50 [2.00, 3.00] | 1.0 | 0.50 [0.00, 1.00] |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| ball possession (%) | 72.3 | n/a | 27.7 | n/a |"),
            std::string::npos)
      << md;
}

TEST(PaperTables, NoGamesIsAnError) {
  EXPECT_THROW(PaperRowsOfGames({}), std::invalid_argument);
}

TEST(PaperTables, PairingIsByStrategyName) {
  EXPECT_TRUE(IsPaperPairing("principle", "simurosot_default"));
  EXPECT_TRUE(IsPaperPairing("principle(k1=0.8)", "simurosot_default()"));
  EXPECT_FALSE(IsPaperPairing("simurosot_default", "principle"));
  EXPECT_FALSE(IsPaperPairing("chaser", "simurosot_default"));
  EXPECT_FALSE(IsPaperPairing("principle(", "simurosot_default"));
}

TEST(PaperTables, StatsJsonRoundTrip) {
  GameStats g = Game(3, 1, 4, 0.625, 0.25);
  g[0].role_share = {{"attacker", 0.2}};
  const TeamStats back = TeamStatsFromJson(TeamStatsJson(g[0]));
  EXPECT_EQ(back.goals, 3);
  EXPECT_EQ(back.passes, 4);
  EXPECT_EQ(back.possession, 0.625);
  EXPECT_EQ(back.TotalFouls(), 1);
  EXPECT_EQ(back.fouls[static_cast<int>(FoulKind::kGoalkeeperCharge)], 1);
  EXPECT_EQ(back.mode_share, g[0].mode_share);
  EXPECT_EQ(back.role_share, g[0].role_share);
  EXPECT_THROW(TeamStatsFromJson(nlohmann::json::object()), std::invalid_argument);
}

// Streams written before goalkeeper_holding existed have no such key: it counts 0.
TEST(PaperTables, AFoulKindOlderStreamsDoNotHaveReadsAsZero) {
  GameStats g = Game(3, 1, 4, 0.625, 0.25);
  nlohmann::json j = TeamStatsJson(g[0]);
  j["fouls"].erase("goalkeeper_holding");
  EXPECT_EQ(TeamStatsJsonError(j), "");
  const TeamStats back = TeamStatsFromJson(j);
  EXPECT_EQ(back.fouls[static_cast<int>(FoulKind::kGoalkeeperHolding)], 0);
  EXPECT_EQ(back.TotalFouls(), 1);
  j["fouls"].erase("goalkeeper_charge");  // fouls_total no longer adds up
  EXPECT_NE(TeamStatsJsonError(j), "");
}

}  // namespace
}  // namespace pitchlab
