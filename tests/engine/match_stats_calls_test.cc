// The statistics of engine/match_stats.h counted from referee calls (goals, own goals,
// disallowed goals, fouls, stalemates) on scripted sequences of TickFacts. Expected
// values are derived from the definitions in the header comment.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::MakeCall;
using testing::Script;

TEST(MatchStatsCalls, GoalsOwnGoalsDisallowedGoalsAndFouls) {
  Script s;
  s.Tick(0, 0, MakeCall(CallKind::kGoal, kHome));
  Call own = MakeCall(CallKind::kGoal, kAway);
  own.own_goal = true;  // home touched last and put it in its own net
  s.Tick(0, 0, own);
  s.Tick(0, 0, MakeCall(CallKind::kDisallowedGoal, kAway, FoulKind::kGoalkeeperCharge));
  s.Tick(0, 0, MakeCall(CallKind::kFoul, kHome, FoulKind::kGoalAreaDefenders));
  s.Tick(0, 0, MakeCall(CallKind::kFoul, kHome, FoulKind::kGoalAreaDefenders));
  s.Tick(0, 0, MakeCall(CallKind::kFoul, kHome, FoulKind::kPenaltyAreaDefenders));
  s.Tick(0, 0, MakeCall(CallKind::kHalfTime, -1));
  s.Tick(0, 0, MakeCall(CallKind::kFullTime, -1));
  const MatchStats m = s.Result();
  const TeamStats& home = m.team[kHome];
  const TeamStats& away = m.team[kAway];
  EXPECT_EQ(home.goals, 1);
  EXPECT_EQ(away.goals, 1);
  EXPECT_EQ(home.own_goals, 1);
  EXPECT_EQ(away.own_goals, 0);
  EXPECT_EQ(home.disallowed_goals, 0);
  EXPECT_EQ(away.disallowed_goals, 1);
  EXPECT_EQ(home.fouls[static_cast<int>(FoulKind::kGoalAreaDefenders)], 2);
  EXPECT_EQ(home.fouls[static_cast<int>(FoulKind::kPenaltyAreaDefenders)], 1);
  EXPECT_EQ(home.TotalFouls(), 3);
  EXPECT_EQ(away.fouls[static_cast<int>(FoulKind::kGoalkeeperCharge)], 1);
  EXPECT_EQ(away.TotalFouls(), 1);
  EXPECT_EQ(home.stalemates + away.stalemates, 0);
}

TEST(MatchStatsCalls, StalematesByHalfGoToTheTeamWhoseHalfHoldsTheBall) {
  StatsConfig by_half;
  by_half.stalemates = StalemateAttribution::kHalf;
  Script s(by_half);
  Call free_ball = MakeCall(CallKind::kFreeBall, -1);
  free_ball.spot = {-0.55, 0.6};  // first half: home's own half (x < 0)
  s.Tick(0, 0, free_ball);
  free_ball.spot = {0.55, -0.6};  // away's
  s.Tick(0, 0, free_ball);
  free_ball.spot = {0.0, 0.6};  // on the halfway line: nobody's
  s.Tick(0, 0, free_ball);
  s.world.half = 1;  // sides swapped: x < 0 is now away's own half
  free_ball.spot = {-0.55, 0.6};
  s.Tick(0, 0, free_ball);
  s.Tick(0, 0, MakeCall(CallKind::kGoalAreaStalemate, kHome));
  const MatchStats m = s.Result();
  EXPECT_EQ(m.team[kHome].stalemates, 2);
  EXPECT_EQ(m.team[kAway].stalemates, 2);
  EXPECT_EQ(m.team[kHome].TotalFouls() + m.team[kAway].TotalFouls(), 0);
}

TEST(MatchStatsCalls, ACallWithoutATeamIsRejectedAndChangesNothing) {
  Script s;
  EXPECT_THROW(s.Tick(0, 0, MakeCall(CallKind::kGoal, -1)), std::invalid_argument);
  try {
    s.Tick(0, 0, MakeCall(CallKind::kFoul, 2, FoulKind::kGoalAreaAttackers));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Call::team"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.Result().ticks, 0);
}

}  // namespace
}  // namespace pitchlab
