// MatchStats::passes (engine/match_stats.h) under the "touch" definition on scripted
// sequences of TickFacts ("control", the default: match_stats_pass_control_test.cc).
// Expected values are derived from the definitions in the header comment.
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::Bit;
using testing::MakeCall;
using testing::Script;

StatsConfig Touch() {
  StatsConfig c;
  c.passes = PassDefinition::kTouch;
  return c;
}

TEST(MatchStatsPasses, TouchThenTeammateAfterMinDistanceCounts) {
  Script s(Touch());
  s.Tick(Bit(1));  // home 1 touches at (0, 0)
  s.world.ball.pos = {0.02, 0.0};
  s.Tick(Bit(1));  // ... and last touches it at (0.02, 0)
  s.world.ball.pos = {0.2, 0.0};
  s.Tick();
  s.world.ball.pos = {0.33, 0.0};  // 0.31 m from the last touch
  s.Tick(Bit(2));
  EXPECT_EQ(s.Result().team[kHome].passes, 1);
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
}

TEST(MatchStatsPasses, DistanceIsFromThePassersLastTouch) {
  Script s(Touch());
  for (int i = 0; i <= 10; ++i) {  // home 1 dribbles from (0, 0) to (0.2, 0)
    s.world.ball.pos = {0.02 * i, 0.0};
    s.Tick(Bit(1));
  }
  s.world.ball.pos = {0.45, 0.0};  // 0.45 m from the first touch, 0.25 m from the last
  s.Tick(Bit(3));
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
}

TEST(MatchStatsPasses, TooShortDoesNotCount) {
  Script s(Touch());
  s.Tick(Bit(1));
  s.world.ball.pos = {0.29, 0.0};
  s.Tick(Bit(2));
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
  // The chain goes on from robot 2's touch: a long pass from there does count.
  s.world.ball.pos = {0.29, 0.5};
  s.Tick(Bit(4));
  EXPECT_EQ(s.Result().team[kHome].passes, 1);
}

TEST(MatchStatsPasses, ToAnOpponentDoesNotCount) {
  Script s(Touch());
  s.Tick(Bit(1));
  s.world.ball.pos = {0.5, 0.0};
  s.Tick(0, Bit(1));  // intercepted
  s.world.ball.pos = {0.5, 0.6};
  s.Tick(Bit(2));  // home again: its chain was broken by the interception
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
}

TEST(MatchStatsPasses, SameRobotTouchingAgainIsNoPass) {
  Script s(Touch());
  s.Tick(0, Bit(3));
  s.world.ball.pos = {-0.5, 0.0};  // off a wall and back, say
  s.Tick(0, Bit(3));
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
}

TEST(MatchStatsPasses, SimultaneousTouchesBreakTheChain) {
  Script s(Touch());
  s.Tick(0, Bit(0));
  s.world.ball.pos = {-0.5, 0.0};
  s.Tick(Bit(2), Bit(1));  // away 1 and home 2 together: nobody's pass
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
  s.world.ball.pos = {-0.5, 0.5};
  s.Tick(0, Bit(2));  // starts a new chain: no pass from away 0 or away 1
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
  s.world.ball.pos = {-0.5, -0.5};
  s.Tick(0, Bit(4));  // from away 2: this one counts
  EXPECT_EQ(s.Result().team[kAway].passes, 1);
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
}

TEST(MatchStatsPasses, ACallBreaksTheChain) {
  Script s(Touch());
  s.Tick(Bit(1));
  s.world.ball.pos = {0.5, 0.0};
  s.Tick(0, 0, MakeCall(CallKind::kFoul, kAway, FoulKind::kGoalAreaAttackers));
  s.world.ball.pos = {0.5, 0.5};
  s.Tick(Bit(2));
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
}

}  // namespace
}  // namespace pitchlab
