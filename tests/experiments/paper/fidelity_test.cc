// The fidelity table (experiments/paper/fidelity.h) on synthetic numbers: the paper's
// range from its per-game values, inside/outside, notes applied and checked.
#include "experiments/paper/fidelity.h"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>
#include <string>

namespace pitchlab {
namespace {

stats::MeanSummary Mean(double mean, double lo, double hi) {
  stats::MeanSummary m;
  m.n = 10;
  m.mean = mean;
  m.ci95 = {lo, hi};
  return m;
}

// A synthetic metric: the paper's home games 1..5 (mean 3), away games 10, 20.
PaperRow Synthetic(std::optional<stats::MeanSummary> a,
                   std::optional<stats::MeanSummary> b) {
  PaperRow r{*FindTeamMetric("goals"), a, b};
  r.metric.paper_home = 3.0;
  r.metric.paper_home_games = {4, 1, 5, 2, 3};
  r.metric.paper_away = 15.0;
  r.metric.paper_away_games = {20, 10};
  return r;
}

const FidelityRow& Find(const std::vector<FidelityRow>& rows, const std::string& team) {
  for (const FidelityRow& r : rows) {
    if (r.team == team) return r;
  }
  throw std::runtime_error("no row for " + team);
}

TEST(Fidelity, RangeFromPerGameValuesAndInsideIncludesTheBounds) {
  const auto rows =
      FidelityRows({Synthetic(Mean(5.0, 4.0, 6.0), Mean(9.9, 9.0, 11.0))}, {});
  ASSERT_EQ(rows.size(), 2u);
  const FidelityRow& home = Find(rows, "home");
  EXPECT_EQ(home.paper_mean, 3.0);
  EXPECT_EQ(*home.paper_min, 1.0);
  EXPECT_EQ(*home.paper_max, 5.0);
  EXPECT_TRUE(*home.inside);  // 5.0 is the top of the range
  const FidelityRow& away = Find(rows, "default");
  EXPECT_EQ(*away.paper_min, 10.0);
  EXPECT_FALSE(*away.inside);  // 9.9 < 10, though its interval overlaps the range
  const std::string md = FidelityTableMarkdown(rows);
  EXPECT_NE(md.find("| goals scored | home | 3 | 1–5 | 5.00 [4.00, 6.00] | inside |  |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| goals scored | default team | 15 | 10–20 | 9.90 [9.00, 11.00] | "
                    "outside | not explained yet |"),
            std::string::npos)
      << md;
}

TEST(Fidelity, ANoteExplainsItsMetricAndTeamOnly) {
  const std::vector<FidelityNote> notes = FidelityNotesFromToml(
      "[[note]]\nmetric = \"goals\"\nteam = \"default\"\ncategory = \"opponent\"\n"
      "evidence = \"Our default team | shoots less.\"\n",
      "notes.toml");
  ASSERT_EQ(notes.size(), 1u);
  const auto rows =
      FidelityRows({Synthetic(Mean(0.0, -1.0, 1.0), Mean(30, 29, 31))}, notes);
  EXPECT_FALSE(Find(rows, "home").note.has_value());
  ASSERT_TRUE(Find(rows, "default").note.has_value());
  const std::string md = FidelityTableMarkdown(rows);
  EXPECT_NE(md.find("| outside | opponent: Our default team \\| shoots less. |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.00 [-1.00, 1.00] | outside | not explained yet |"),
            std::string::npos)
      << md;
  const nlohmann::ordered_json j = FidelityTableJson(rows);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["team"], "home");
  EXPECT_EQ(j[0]["why"], "not explained yet");
  EXPECT_EQ(j[1]["why"]["category"], "opponent");
  EXPECT_EQ(j[1]["paper"]["min"], 10.0);
  EXPECT_EQ(j[1]["inside"], false);
}

TEST(Fidelity, MissingOursIsNotApplicable) {
  const auto rows = FidelityRows({Synthetic(std::nullopt, std::nullopt)}, {});
  EXPECT_FALSE(Find(rows, "home").inside.has_value());
  EXPECT_NE(FidelityTableMarkdown(rows).find("| n/a | n/a |  |"), std::string::npos);
}

TEST(Fidelity, EveryPaperFigureIsARowWithItsTenGames) {
  std::vector<PaperRow> rows;
  for (const TeamMetric& m : TeamMetrics()) {
    if (m.paper_home || m.paper_away) rows.push_back({m, std::nullopt, std::nullopt});
  }
  const auto fidelity = FidelityRows(rows, {});
  // 7 statistics for both teams, and the 2 tactic shares of the paper's team.
  EXPECT_EQ(fidelity.size(), 16u);
  for (const PaperRow& r : rows) {
    for (const auto& [avg, games] :
         {std::pair{r.metric.paper_home, r.metric.paper_home_games},
          std::pair{r.metric.paper_away, r.metric.paper_away_games}}) {
      if (!avg) continue;
      ASSERT_EQ(games.size(), 10u) << r.metric.key;
      // The paper's averages are its games' means (to its rounding).
      EXPECT_NEAR(std::accumulate(games.begin(), games.end(), 0.0) / 10.0, *avg, 0.051)
          << r.metric.key;
    }
  }
}

TEST(Fidelity, BadNotesAreRefusedSayingWhatIsAllowed) {
  auto error = [](const std::string& text) {
    try {
      FidelityNotesFromToml(text, "n.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "[[note]]\nmetric = \"passes\"\nteam = \"home\"\n";
  EXPECT_NE(error(head + "category = \"luck\"\nevidence = \"x\"\n")
                .find("definition, rules, opponent, physics, strategy"),
            std::string::npos);
  EXPECT_NE(
      error("[[note]]\nmetric = \"shots\"\nteam = \"home\"\ncategory = \"physics\"\n"
            "evidence = \"x\"\n")
          .find("'shots'"),
      std::string::npos);
  EXPECT_NE(error(head + "category = \"physics\"\n").find("evidence"), std::string::npos);
  EXPECT_NE(error("[[note]]\nmetric = \"mode.attack_pct\"\nteam = \"default\"\n"
                  "category = \"physics\"\nevidence = \"x\"\n")
                .find("no 'mode.attack_pct' figure"),
            std::string::npos);
  const std::string one = head + "category = \"physics\"\nevidence = \"x\"\n";
  EXPECT_NE(error(one + one).find("second note"), std::string::npos);
}

}  // namespace
}  // namespace pitchlab
