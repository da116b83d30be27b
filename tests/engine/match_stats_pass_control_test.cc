// MatchStats::passes under the "control" definition (the default; engine/match_stats.h)
// on scripted sequences of TickFacts, beside "touch" where the two differ. Expected
// values are derived from the definitions in the header comment (control distance
// 0.10 m, pass distance 0.30 m).
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::Bit;
using testing::MakeCall;
using testing::Script;

StatsConfig Passes(PassDefinition rule) {
  StatsConfig c;
  c.passes = rule;
  return c;
}

// Home 1 and home 2 chase the ball side by side from x = 0 to x = 0.35, both within
// the control distance, home 1 always the nearer; home 1 touches it first, home 2 last.
void ChaseSideBySide(Script& s) {
  for (int i = 0; i <= 7; ++i) {
    const double x = 0.05 * i;
    s.world.ball.pos = {x, 0.0};
    s.world.robots[kHome][1].pos = {x - 0.06, 0.03};   // 0.067 m from the ball
    s.world.robots[kHome][2].pos = {x - 0.07, -0.03};  // 0.076 m
    s.Tick(i == 0 ? Bit(1) : i == 7 ? Bit(2) : 0);
  }
}

TEST(MatchStatsPassControl, TwoChasersTouchingInTurnAreAPassOnlyUnderTouch) {
  Script touch(Passes(PassDefinition::kTouch));
  ChaseSideBySide(touch);
  EXPECT_EQ(touch.Result().team[kHome].passes, 1);  // 0.35 m between the touches
  Script control(Passes(PassDefinition::kControl));
  ChaseSideBySide(control);
  EXPECT_EQ(control.Result().team[kHome].passes, 0);  // home 1 controlled it throughout
}

TEST(MatchStatsPassControl, TheBallTravellingToATeammateWhoControlsItIsAPass) {
  for (const double to : {0.5, 0.7}) {
    Script s;            // the default: control
    ChaseSideBySide(s);  // home 1 last controls it at x = 0.35
    s.world.robots[kHome][1].pos = {0.2, 0.3};
    s.world.robots[kHome][2].pos = {0.2, -0.3};
    s.world.ball.pos = {0.45, 0.0};
    s.Tick();  // in flight: nobody within 0.10 m
    s.world.ball.pos = {to, 0.0};
    s.world.robots[kHome][3].pos = {to - 0.06, 0.0};
    s.Tick();  // home 3 controls it, 0.15 m / 0.35 m from where home 1 last did
    EXPECT_EQ(s.Result().team[kHome].passes, to == 0.7 ? 1 : 0) << to;
  }
}

TEST(MatchStatsPassControl, AnOpponentsControlInBetweenBreaksTheChain) {
  Script s;
  s.world.robots[kHome][1].pos = {-0.06, 0.0};
  s.Tick();  // home 1 controls at (0, 0)
  s.Park(kHome, 1);
  s.world.ball.pos = {0.2, 0.0};
  s.world.robots[kAway][1].pos = {0.26, 0.0};
  s.Tick();  // away 1 controls at (0.2, 0)
  s.Park(kAway, 1);
  s.world.ball.pos = {0.6, 0.0};
  s.world.robots[kHome][2].pos = {0.54, 0.0};
  s.Tick();  // home 2: 0.6 m from home 1's control, but away had it in between
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
}

TEST(MatchStatsPassControl, ATeammateTakingOverTooSoonCarriesTheChainOn) {
  Script s;
  s.world.robots[kHome][1].pos = {-0.06, 0.0};
  s.Tick();  // home 1 at (0, 0)
  s.Park(kHome, 1);
  s.world.ball.pos = {0.1, 0.0};
  s.world.robots[kHome][2].pos = {0.04, 0.0};
  s.Tick();  // home 2 takes over 0.1 m on: no pass
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
  s.Park(kHome, 2);
  s.world.ball.pos = {0.38, 0.0};
  s.world.robots[kHome][3].pos = {0.32, 0.0};
  s.Tick();  // 0.38 m from home 1's control but 0.28 m from home 2's: no pass
  EXPECT_EQ(s.Result().team[kHome].passes, 0);
  s.Park(kHome, 3);
  s.world.ball.pos = {0.7, 0.0};
  s.world.robots[kHome][4].pos = {0.64, 0.0};
  s.Tick();  // 0.32 m from home 3's: a pass
  EXPECT_EQ(s.Result().team[kHome].passes, 1);
}

TEST(MatchStatsPassControl, TheSameRobotAgainOrACallInBetweenIsNoPass) {
  Script s;
  s.world.robots[kAway][2].pos = {0.06, 0.0};
  s.Tick();
  s.world.ball.pos = {0.5, 0.0};
  s.world.robots[kAway][2].pos = {0.56, 0.0};
  s.Tick();  // away 2 again, 0.5 m on
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
  s.Tick(0, 0, MakeCall(CallKind::kFoul, kHome, FoulKind::kGoalAreaAttackers));
  s.Park(kAway, 2);
  s.world.ball.pos = {0.0, 0.5};
  s.world.robots[kAway][3].pos = {0.06, 0.5};
  s.Tick();  // away 3 after the call: a new chain
  EXPECT_EQ(s.Result().team[kAway].passes, 0);
}

}  // namespace
}  // namespace pitchlab
