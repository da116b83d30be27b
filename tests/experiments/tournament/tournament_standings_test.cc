// The standings text of progress lines, on scripted tallies.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pitchlab
