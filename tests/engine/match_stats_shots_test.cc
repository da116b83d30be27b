// MatchStats::shots (engine/match_stats.h) on scripted sequences of TickFacts.
// Expected values are derived from the definitions in the header comment.
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::Bit;
using testing::MakeCall;
using testing::Script;

// Home touches the ball at (0.5, y0) for one tick, then the ball leaves with velocity
// `v` and rolls untouched for 8 ticks (the release tick + 7 moves: 0.12 m at 1.05 m/s,
// past the 0.10 m confirmation).
// In the first half home attacks the goal line at x = +1.1, 0.6 m ahead.
int HomeShotsAfterRelease(Vec2 v, int half = 0, double y0 = 0.0) {
  Script s;
  s.world.half = half;
  s.world.ball.pos = {0.5, y0};
  s.Tick(Bit(4));
  s.world.ball.vel = v;
  s.Roll(8);
  return s.Result().team[kHome].shots;
}

TEST(MatchStatsShots, NotConfirmedUntilTheBallTravelsTheConfirmationDistance) {
  Script s;
  s.world.ball.pos = {0.5, 0.0};
  s.Tick(Bit(4));
  s.world.ball.vel = {2.0, 0.0};
  s.Roll(2);  // released on the first of these ticks; 0.033 m since
  EXPECT_EQ(s.Result().team[kHome].shots, 0);
  s.Roll(3);  // 0.133 m since the release
  EXPECT_EQ(s.Result().team[kHome].shots, 1);
}

TEST(MatchStatsShots, DribblingTowardsTheGoalIsNotAStreamOfShots) {
  // A robot pushing the ball at 2 m/s touches and releases it every other tick.
  Script s;
  s.world.ball.pos = {0.0, 0.0};
  s.world.ball.vel = {2.0, 0.0};
  for (int i = 0; i < 30; ++i) {
    s.world.ball.pos += s.world.ball.vel / 60.0;
    s.Tick(i % 2 == 0 ? Bit(1) : 0);
  }
  EXPECT_EQ(s.Result().team[kHome].shots, 0);
}

TEST(MatchStatsShots, AShotThatGoesInBeforeConfirmationCounts) {
  Script s;
  s.world.ball.pos = {1.05, 0.0};
  s.Tick(Bit(4));
  s.world.ball.vel = {2.0, 0.0};
  s.world.ball.pos = {1.09, 0.0};
  s.Tick(0, 0, MakeCall(CallKind::kGoal, kHome));
  EXPECT_EQ(s.Result().team[kHome].shots, 1);
  EXPECT_EQ(s.Result().team[kHome].goals, 1);
}

TEST(MatchStatsShots, ATouchBeforeConfirmationCancelsTheShot) {
  Script s;
  s.world.ball.pos = {0.5, 0.0};
  s.Tick(Bit(4));
  s.world.ball.vel = {2.0, 0.0};
  s.Roll(1);
  s.Tick(0, Bit(0));  // the away goalkeeper... or anyone, blocks it at once
  s.Roll(5);
  EXPECT_EQ(s.Result().team[kHome].shots, 0);
}

TEST(MatchStatsShots, ReleaseTowardsTheGoalIsAShot) {
  EXPECT_EQ(HomeShotsAfterRelease({2.0, 0.0}), 1);
  // y at the line: 0.6 * 0.6 / 2 = 0.18 < 0.2 (half the goal width).
  EXPECT_EQ(HomeShotsAfterRelease({2.0, 0.6}), 1);
}

TEST(MatchStatsShots, TooSlowToReachTheLineIsNoShot) {
  // Rolls v^2 / (2 * 0.9) m: reaching 0.6 m takes v >= sqrt(1.08) = 1.0392 m/s.
  EXPECT_EQ(HomeShotsAfterRelease({1.05, 0.0}), 1);
  EXPECT_EQ(HomeShotsAfterRelease({1.03, 0.0}), 0);
}

TEST(MatchStatsShots, WideOfThePostsIsNoShot) {
  EXPECT_EQ(HomeShotsAfterRelease({2.0, 0.8}), 0);   // y at the line 0.24
  EXPECT_EQ(HomeShotsAfterRelease({2.0, -0.8}), 0);  // -0.24
  EXPECT_EQ(HomeShotsAfterRelease({2.0, 0.0}, 0, 0.25), 0);
}

TEST(MatchStatsShots, AwayFromTheGoalIsNoShotAndSidesSwapAtHalfTime) {
  EXPECT_EQ(HomeShotsAfterRelease({-2.0, 0.0}), 0);
  EXPECT_EQ(HomeShotsAfterRelease({2.0, 0.0}, 1), 0);  // second half: home attacks -x
  // Second half, towards -x: from x = 0.5 the line at -1.1 is 1.6 m ahead and a 2 m/s
  // ball rolls 2.22 m.
  EXPECT_EQ(HomeShotsAfterRelease({-2.0, 0.0}, 1), 1);
}

TEST(MatchStatsShots, CountedOncePerTouchForTheTeamThatTouched) {
  Script s;
  s.world.ball.pos = {0.5, 0.0};
  // Away attacks -x in the first half; its robots touch for three ticks.
  for (int i = 0; i < 3; ++i) s.Tick(0, i == 1 ? Bit(1) | Bit(2) : Bit(1));
  s.world.ball.vel = {-3.0, 0.0};
  s.Roll(5);
  EXPECT_EQ(s.Result().team[kAway].shots, 1);
  EXPECT_EQ(s.Result().team[kHome].shots, 0);
}

TEST(MatchStatsShots, NoDecelerationMeansEveryBallTowardsTheMouthArrives) {
  Script s({}, {}, /*rolling_deceleration=*/0.0);
  s.world.ball.pos = {-1.0, 0.0};
  s.Tick(Bit(1));
  s.world.ball.vel = {0.1, 0.0};  // 2.1 m to go, slowly
  s.Roll(61, 0.0);
  EXPECT_EQ(s.Result().team[kHome].shots, 1);
}

}  // namespace
}  // namespace pitchlab
