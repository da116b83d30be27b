// The standings text of progress lines, on scripted tallies.
#include <gtest/gtest.h>

#include "experiments/tournament/series_summary.h"
#include "experiments/tournament/standings.h"

namespace pitchlab {
namespace {

// A game line with just the score, as EncounterTally reads it.
nlohmann::ordered_json Score(int home, int away) { return {{"score", {home, away}}}; }

// Feeds `tally` one game of pair `pair`, side `side`, with a's and b's goals.
void AddGame(EncounterTally& tally, std::int64_t pair, int side, int a_goals,
             int b_goals) {
  Job job;
  job.pair = pair;
  job.side = side;
  tally.Add(job, side == 0 ? Score(a_goals, b_goals) : Score(b_goals, a_goals));
}

TEST(Standings, TwoEntrantsShowWinsDrawsLossesAndScore) {
  std::vector<EncounterTally> tallies(1);
  const std::vector<std::string> entrants = {"chaser", "idle"};
  const std::vector<EncounterDef> encounters = {{0, 1, nullptr}};
  EXPECT_EQ(StandingsText(entrants, encounters, tallies), "");
  AddGame(tallies[0], 0, 0, 3, 0);  // win
  AddGame(tallies[0], 0, 1, 1, 1);  // draw
  AddGame(tallies[0], 1, 0, 0, 2);  // loss
  AddGame(tallies[0], 1, 1, 2, 1);  // win: 2.5 points of 4
  EXPECT_EQ(EncounterStatus(tallies[0]), "W-D-L 2-1-1 62.5%");
  EXPECT_EQ(StandingsText(entrants, encounters, tallies),
            "chaser-idle W-D-L 2-1-1 62.5%");
}

TEST(Standings, LongNamesAreShortenedToFit) {
  std::vector<EncounterTally> tallies(1);
  AddGame(tallies[0], 0, 0, 1, 0);
  const std::vector<std::string> entrants = {"principle(params=results/tuned/best.toml)",
                                             "simurosot_default"};
  const std::string text = StandingsText(entrants, {{0, 1, nullptr}}, tallies, 45);
  EXPECT_LE(text.size(), 45u) << text;
  EXPECT_EQ(text, "principle(p~-simurosot_de~ W-D-L 1-0-0 100.0%");
  EXPECT_EQ(text.rfind("princip", 0), 0u) << text;
  EXPECT_NE(text.find('~'), std::string::npos) << text;
  EXPECT_EQ(ShortName("abcdef", 4), "abc~");
  EXPECT_EQ(ShortName("abc", 4), "abc");
}

TEST(Standings, ARoundRobinShowsTheLeadersByPoints) {
  const std::vector<std::string> entrants = {"a", "b", "c"};
  const auto encounters = RoundRobin(3);  // a-b, a-c, b-c
  std::vector<EncounterTally> tallies(encounters.size());
  EXPECT_EQ(StandingsText(entrants, encounters, tallies), "");
  // a-b: b wins both; a-c: a wins one, draws one; b-c: draw, draw.
  AddGame(tallies[0], 0, 0, 0, 1);
  AddGame(tallies[0], 0, 1, 0, 2);
  AddGame(tallies[1], 0, 0, 1, 0);
  AddGame(tallies[1], 0, 1, 0, 0);
  AddGame(tallies[2], 0, 0, 1, 1);
  AddGame(tallies[2], 0, 1, 2, 2);
  // b: 2 + 1 = 3/4; a: 0 + 1.5 = 1.5/4; c: 0.5 + 1 = 1.5/4 (tie: entrant order).
  EXPECT_EQ(StandingsText(entrants, encounters, tallies), "top: b 3/4, a 1.5/4, c 1.5/4");
  // Too little room for everyone: the rest is counted.
  EXPECT_EQ(StandingsText(entrants, encounters, tallies, 24), "top: b 3/4, +2 more");
  // A tie on points goes to the entrant with fewer games.
  AddGame(tallies[1], 1, 0, 0, 0);  // a-c draw: a 2/5, c 2/5
  AddGame(tallies[0], 1, 0, 3, 0);  // a beats b: a 3/6, b 3/5
  EXPECT_EQ(StandingsText(entrants, encounters, tallies), "top: b 3/5, a 3/6, c 2/5");
}

TEST(Standings, ManyEntrantsStayWithinTheLimit) {
  std::vector<std::string> entrants;
  for (int i = 0; i < 12; ++i)
    entrants.push_back("principle(k1=0." + std::to_string(i) + "5)");
  const auto encounters = RoundRobin(12);
  std::vector<EncounterTally> tallies(encounters.size());
  for (std::size_t e = 0; e < encounters.size(); ++e) AddGame(tallies[e], 0, 0, 1, 0);
  const std::string text = StandingsText(entrants, encounters, tallies, 45);
  EXPECT_LE(text.size(), 45u) << text;
  // Entrant 0 won all its 11 games; it leads.
  EXPECT_EQ(text.rfind("top: principle(k1=0.05) 11/11", 0), 0u) << text;
  EXPECT_NE(text.find("more"), std::string::npos) << text;
}

TEST(TableLabels, CutInTheMiddleSoThatTwoLibrariesOfOneFolderDiffer) {
  const std::string a = "plugin(lib=../club/teams/build/release/team_a.so)";
  const std::string b = "plugin(lib=../club/teams/build/release/team_b.so)";
  // Cut at the end (the old way) the two look the same; in the middle they do not.
  EXPECT_EQ(a.substr(0, 40), b.substr(0, 40));
  const std::string sa = MiddleShortName(a, 20), sb = MiddleShortName(b, 20);
  EXPECT_EQ(sa.size(), 20u);
  EXPECT_NE(sa, sb);
  EXPECT_EQ(sa, "plugin~se/team_a.so)");
  EXPECT_EQ(MiddleShortName("chaser", 20), "chaser");
  // Never inside a UTF-8 character (each "é" is two bytes).
  const std::string accents = "ééééééééééééééééééééé";
  const std::string cut = MiddleShortName(accents, 10);
  EXPECT_LE(cut.size(), 10u);
  EXPECT_EQ(cut.size() % 2, 1u) << cut;  // whole characters and the '~'

  // Labels that a cut would make alike are given whole.
  const std::string c = "principle(k1=0.8,possession_distance=0.09,swap_margin=0.0601)";
  const std::string d = "principle(k1=0.9,possession_distance=0.09,swap_margin=0.0601)";
  ASSERT_EQ(MiddleShortName(c, 20), MiddleShortName(d, 20));
  const std::vector<std::string> labels = DistinctLabels({c, d, "wall", a}, 20);
  EXPECT_EQ(labels[0], c);
  EXPECT_EQ(labels[1], d);
  EXPECT_EQ(labels[2], "wall");
  EXPECT_EQ(labels[3], MiddleShortName(a, 20));  // distinct already: stays short
}

TEST(TableLabels, SeriesTableShowsDistinctLabelsInAlignedColumns) {
  SeriesSummary s;
  s.games = 2;
  s.a = {{"goals", 1.0, 0.5}};
  s.b = {{"goals", 2.0, 0.25}};
  const std::string a = "plugin(lib=../club/teams/build/release/team_a.so)";
  const std::string b = "plugin(lib=../club/teams/build/release/team_b.so)";
  const std::string text = SeriesTable(s, a, b);
  EXPECT_NE(text.find(MiddleShortName(a, 20)), std::string::npos) << text;
  EXPECT_NE(text.find(MiddleShortName(b, 20)), std::string::npos) << text;
  // Header and rows end in the same column (fmt pads "±" as one character).
  const std::string header = text.substr(0, text.find('\n'));
  const std::string row = text.substr(
      header.size() + 1, text.find('\n', header.size() + 1) - header.size() - 1);
  auto columns = [](const std::string& line) {
    std::size_t n = 0;
    for (const char ch : line) n += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
    return n;
  };
  EXPECT_EQ(columns(header), columns(row)) << text;
  // Two specs that a cut makes alike widen the columns instead.
  const std::string c = "principle(k1=0.8,possession_distance=0.09,swap_margin=0.0601)";
  const std::string d = "principle(k1=0.9,possession_distance=0.09,swap_margin=0.0601)";
  const std::string wide = SeriesTable(s, c, d);
  EXPECT_NE(wide.find(c), std::string::npos) << wide;
  EXPECT_NE(wide.find(d), std::string::npos) << wide;
}

}  // namespace
}  // namespace pitchlab
