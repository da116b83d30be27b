// MatchStats::stalemates under each attribution (StatsConfig::stalemates,
// engine/match_stats.h): to the pinning team(s), by half, to nobody.
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::MakeCall;
using testing::Script;

// Three stalemates in the first half (away's own half is x > 0):
//  1. a free ball at (0.3, 0.2), spot in away's half, home 1 pinning it (0.05 m);
//  2. the same with away 1 pinning it too (0.05 m on the other side);
//  3. a goal-area stalemate in home's goal area (Call::team = home) with no robot within
//     0.10 m of the ball (the nearest, home 3, is 0.18 m away).
MatchStats Play(StalemateAttribution rule) {
  StatsConfig config;
  config.stalemates = rule;
  Script s(config);
  Call free_ball = MakeCall(CallKind::kFreeBall, -1);
  free_ball.spot = {0.55, 0.3};
  s.world.ball.pos = {0.3, 0.2};
  s.world.robots[kHome][1].pos = {0.25, 0.2};
  s.Tick(0, 0, free_ball);
  s.world.robots[kAway][1].pos = {0.35, 0.2};
  s.Tick(0, 0, free_ball);
  s.Park(kHome, 1);
  s.Park(kAway, 1);
  s.world.ball.pos = {-0.9, 0.45};
  s.Tick(0, 0, MakeCall(CallKind::kGoalAreaStalemate, kHome));
  return s.Result();
}

TEST(MatchStatsStalemateAttributions, PinningChargesTheTeamsWhoseRobotsBlockTheBall) {
  const MatchStats m = Play(StalemateAttribution::kPinning);
  EXPECT_EQ(m.team[kHome].stalemates, 2);  // 1 and 2
  EXPECT_EQ(m.team[kAway].stalemates, 1);  // 2; 3 had nobody near
}

TEST(MatchStatsStalemateAttributions, HalfChargesTheTeamWhoseHalfHoldsTheBall) {
  const MatchStats m = Play(StalemateAttribution::kHalf);
  EXPECT_EQ(m.team[kHome].stalemates, 1);  // 3, its goal area
  EXPECT_EQ(m.team[kAway].stalemates, 2);  // 1 and 2, spots in its half
}

TEST(MatchStatsStalemateAttributions, NobodyChargesNoTeam) {
  const MatchStats m = Play(StalemateAttribution::kNobody);
  EXPECT_EQ(m.team[kHome].stalemates, 0);
  EXPECT_EQ(m.team[kAway].stalemates, 0);
}

TEST(MatchStatsStalemateAttributions, PinDistanceIsTheFieldsValue) {
  StatsConfig config;
  config.pin_distance = 0.04;  // home 1 at 0.05 m no longer pins
  Script s(config);
  Call free_ball = MakeCall(CallKind::kFreeBall, -1);
  s.world.ball.pos = {0.3, 0.2};
  s.world.robots[kHome][1].pos = {0.25, 0.2};
  s.Tick(0, 0, free_ball);
  EXPECT_EQ(s.Result().team[kHome].stalemates, 0);
}

}  // namespace
}  // namespace pitchlab
