// Parsing and meaning of replay selections (--keep-replays / keep_replays).
#include "experiments/run/replays/replay_selection.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "experiments/run/stream/game_stream.h"

namespace pitchlab {
namespace {

GameFacts Quiet() { return {}; }  // 0-0, nothing happened
GameFacts WithOwnGoal() {
  GameFacts f;
  f.goals = 1;
  f.own_goals = 1;
  return f;
}

TEST(ReplaySelection, EmptyAndNoneSelectNothing) {
  for (const char* text : {"", "  ", "none", "first:0", "none+all"}) {
    const ReplaySelection s = ReplaySelection::Parse(text);
    EXPECT_TRUE(s.SelectsNothing()) << text;
    EXPECT_FALSE(s.Selects(0, WithOwnGoal())) << text;
    EXPECT_EQ(s.SelectsBeforePlay(0), false) << text;
  }
  EXPECT_TRUE(ReplaySelection().SelectsNothing());
  EXPECT_EQ(ReplaySelection().text(), "none");
}

TEST(ReplaySelection, FirstNIsDecidedBeforePlay) {
  const ReplaySelection s = ReplaySelection::Parse("first:3");
  EXPECT_FALSE(s.SelectsNothing());
  EXPECT_EQ(s.SelectsBeforePlay(0), true);
  EXPECT_EQ(s.SelectsBeforePlay(2), true);
  EXPECT_EQ(s.SelectsBeforePlay(3), false);
  EXPECT_TRUE(s.Selects(2, Quiet()));
  EXPECT_FALSE(s.Selects(3, WithOwnGoal()));
  EXPECT_EQ(s.text(), "first:3");
}

TEST(ReplaySelection, OutcomeTermsWaitForTheOutcome) {
  const ReplaySelection s = ReplaySelection::Parse("own_goals");
  EXPECT_FALSE(s.SelectsBeforePlay(5).has_value());
  EXPECT_TRUE(s.Selects(5, WithOwnGoal()));
  EXPECT_FALSE(s.Selects(5, Quiet()));
  GameFacts goal_only;
  goal_only.goals = 2;
  EXPECT_FALSE(s.Selects(5, goal_only));
  EXPECT_TRUE(ReplaySelection::Parse("goals").Selects(5, goal_only));
  GameFacts foul;
  foul.fouls = 1;
  EXPECT_TRUE(ReplaySelection::Parse("fouls").Selects(0, foul));
  EXPECT_FALSE(ReplaySelection::Parse("fouls").Selects(0, goal_only));
  GameFacts disallowed;
  disallowed.disallowed_goals = 1;
  EXPECT_TRUE(ReplaySelection::Parse("disallowed").Selects(0, disallowed));
  GameFacts draw;
  draw.draw = true;
  EXPECT_TRUE(ReplaySelection::Parse("draws").Selects(0, draw));
  EXPECT_FALSE(ReplaySelection::Parse("draws").Selects(0, goal_only));
}

TEST(ReplaySelection, JobListsTakeTheNumbersAfterACommaAndCombineWithOr) {
  const ReplaySelection s = ReplaySelection::Parse("own_goals, jobs:17,3 ,3");
  EXPECT_EQ(s.text(), "own_goals,jobs:3,17");
  EXPECT_EQ(s.SelectsBeforePlay(3), true);
  EXPECT_EQ(s.SelectsBeforePlay(17), true);
  EXPECT_FALSE(s.SelectsBeforePlay(4).has_value());  // an own goal may still select it
  EXPECT_TRUE(s.Selects(4, WithOwnGoal()));
  EXPECT_FALSE(s.Selects(4, Quiet()));
  EXPECT_TRUE(s.Selects(17, Quiet()));
}

TEST(ReplaySelection, PlusIsAndAndBindsTighterThanComma) {
  const ReplaySelection s = ReplaySelection::Parse("goals+first:100,jobs:500");
  EXPECT_EQ(s.SelectsBeforePlay(150), false);  // beyond first:100 and not job 500
  EXPECT_FALSE(s.SelectsBeforePlay(50).has_value());
  EXPECT_TRUE(s.Selects(50, WithOwnGoal()));
  EXPECT_FALSE(s.Selects(50, Quiet()));
  EXPECT_EQ(s.SelectsBeforePlay(500), true);
  // Two job lists in one alternative: their intersection; canonical form parses back.
  // ("7" extends the last jobs: list, {6} becomes {6, 7}; the first list is {6}.)
  const ReplaySelection both = ReplaySelection::Parse("jobs:6+fouls+jobs:6,7");
  EXPECT_EQ(both.text(), "fouls+jobs:6");
  EXPECT_EQ(ReplaySelection::Parse(both.text()).text(), both.text());
  GameFacts foul;
  foul.fouls = 2;
  EXPECT_TRUE(both.Selects(6, foul));
  EXPECT_FALSE(both.Selects(7, foul));
  EXPECT_FALSE(both.Selects(6, Quiet()));
  EXPECT_EQ(ReplaySelection::Parse("goals+jobs:4,2").text(), "goals+jobs:2,4");
  EXPECT_TRUE(ReplaySelection::Parse("jobs:1+jobs:2").SelectsNothing());
  EXPECT_TRUE(ReplaySelection::Parse("all").Selects(123456, Quiet()));
}

void ExpectBad(const std::string& text, const std::string& must_mention) {
  try {
    ReplaySelection::Parse(text);
    ADD_FAILURE() << "'" << text << "' was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("keep_replays"), std::string::npos) << what;
    EXPECT_NE(what.find(must_mention), std::string::npos) << what;
    EXPECT_NE(what.find("allowed terms"), std::string::npos) << what;
  }
}

TEST(ReplaySelection, BadTextIsRefusedWithTheTermAndTheAllowedOnes) {
  ExpectBad("goal", "unknown term 'goal'");
  ExpectBad("own_goals,Fouls", "unknown term 'Fouls'");
  ExpectBad("first:", "whole number");
  ExpectBad("first:-1", "whole number");
  ExpectBad("first:2x", "whole number");
  ExpectBad("first:99999999999999999999", "whole number");
  ExpectBad("jobs:", "job index");
  ExpectBad("17", "follows no 'jobs:' list");
  ExpectBad("goals,17", "follows no 'jobs:' list");
  ExpectBad("jobs:3+goals,17", "follows no 'jobs:' list");
  ExpectBad("goals,", "empty term");
  ExpectBad("+goals", "empty term");
}

TEST(ReplaySelection, FactsFromAGameLineMatchTheResult) {
  MatchResult r;
  r.score = {2, 1};
  r.stats.team[0].own_goals = 1;
  r.stats.team[1].disallowed_goals = 1;
  r.stats.team[1].fouls[1] = 2;
  r.stats.team[0].fouls[2] = 1;
  r.hash = 0x0123456789abcdefULL;
  Job job;
  job.index = 4;
  job.home = job.away = MakeEntrant("idle");
  const nlohmann::ordered_json line = GameJson(job, r);
  for (const GameFacts& f : {FactsOf(r), FactsOf(line)}) {
    EXPECT_EQ(f.goals, 3);
    EXPECT_EQ(f.own_goals, 1);
    EXPECT_EQ(f.fouls, 3);
    EXPECT_EQ(f.disallowed_goals, 1);
    EXPECT_FALSE(f.draw);
  }
}

}  // namespace
}  // namespace pitchlab
