// MatchStats::possession (engine/match_stats.h) on scripted sequences of TickFacts.
// Expected values are derived from the definitions in the header comment.
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::MakeCall;
using testing::Script;

TEST(MatchStatsPossession, ControlPersistsWhileTheBallIsInFlight) {
  Script s;
  for (int i = 0; i < 3; ++i) s.Tick();  // nobody near yet: counts for nobody
  s.world.robots[kHome][1].pos = {-0.05, 0.0};
  for (int i = 0; i < 2; ++i) s.Tick();  // home controls
  s.Park(kHome, 1);
  s.world.ball.pos = {0.4, 0.0};         // kicked: in flight, nobody near
  for (int i = 0; i < 4; ++i) s.Tick();  // still home's
  s.world.robots[kAway][2].pos = {0.45, 0.0};
  for (int i = 0; i < 3; ++i) s.Tick();  // away controls
  const MatchStats m = s.Result();
  EXPECT_EQ(m.ticks, 12);
  EXPECT_DOUBLE_EQ(m.team[kHome].possession, 6.0 / 9.0);
  EXPECT_DOUBLE_EQ(m.team[kAway].possession, 3.0 / 9.0);
}

TEST(MatchStatsPossession, ContestedBallGoesToTheNearerTeamAndTiesToNobody) {
  Script s;
  s.world.robots[kHome][1].pos = {-0.08, 0.0};  // within 0.10 m
  s.world.robots[kAway][1].pos = {0.12, 0.0};   // out of reach
  for (int i = 0; i < 2; ++i) s.Tick();         // home: 2
  s.world.robots[kAway][1].pos = {0.03, 0.0};   // both within reach, away nearer
  for (int i = 0; i < 3; ++i) s.Tick();         // away: 3
  s.world.robots[kHome][1].pos = {-0.05, 0.0};
  s.world.robots[kAway][1].pos = {0.05, 0.0};  // exactly as near: contested
  for (int i = 0; i < 2; ++i) s.Tick();        // nobody
  s.Park(kHome, 1);
  s.Park(kAway, 1);
  s.Tick();  // nobody near: away (last) keeps it
  const MatchStats m = s.Result();
  EXPECT_EQ(m.ticks, 8);
  EXPECT_DOUBLE_EQ(m.team[kHome].possession, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.team[kAway].possession, 4.0 / 6.0);
}

TEST(MatchStatsPossession, NoControlAtAllGivesZeroForBoth) {
  Script s;
  for (int i = 0; i < 5; ++i) s.Tick();
  const MatchStats m = s.Result();
  EXPECT_EQ(m.team[kHome].possession, 0.0);
  EXPECT_EQ(m.team[kAway].possession, 0.0);
}

TEST(MatchStatsPossession, ACallEndsControl) {
  Script s;
  s.world.robots[kHome][1].pos = {-0.05, 0.0};
  for (int i = 0; i < 2; ++i) s.Tick();  // home: 2
  s.Park(kHome, 1);
  Call free_ball = MakeCall(CallKind::kFreeBall, -1);
  free_ball.spot = {0.0, 0.0};
  s.Tick(0, 0, free_ball);               // the call's own tick is still home's: 3
  for (int i = 0; i < 3; ++i) s.Tick();  // ball placed, nobody near: nobody
  s.world.robots[kAway][1].pos = {0.05, 0.0};
  s.Tick();  // away: 1
  const MatchStats m = s.Result();
  EXPECT_DOUBLE_EQ(m.team[kHome].possession, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.team[kAway].possession, 1.0 / 4.0);
}

}  // namespace
}  // namespace pitchlab
