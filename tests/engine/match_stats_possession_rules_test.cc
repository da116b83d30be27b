// MatchStats::possession under each definition (StatsConfig::possession,
// engine/match_stats.h) on one scripted sequence, with the shares computed by hand.
#include <gtest/gtest.h>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::Bit;
using testing::Script;

// Nine ticks (distances are exact in binary where ties matter):
//  t0     ball at the centre, home 2 and away 2 both 1 m away, nobody touches
//  t1-t2  home 1 at 0.05 m: home controls; it touches in t1 only
//  t3-t5  ball in flight at (0.5, 0): nobody within 0.10 m; away 2 (at 1, 0) nearest
//  t6-t7  away 2 at 0.0625 m: away controls; it touches in t7 only
//  t8     home 2 and away 2 both at 0.0625 m, both touching: contested
MatchStats Play(PossessionDefinition rule) {
  StatsConfig config;
  config.possession = rule;
  Script s(config);
  s.Tick();
  s.world.robots[kHome][1].pos = {-0.05, 0.0};
  s.Tick(Bit(1));
  s.Tick();
  s.Park(kHome, 1);
  s.world.ball.pos = {0.5, 0.0};
  for (int i = 0; i < 3; ++i) s.Tick();
  s.world.robots[kAway][2].pos = {0.5625, 0.0};
  s.Tick();
  s.Tick(0, Bit(2));
  s.world.robots[kHome][2].pos = {0.4375, 0.0};
  s.Tick(Bit(2), Bit(2));
  return s.Result();
}

TEST(MatchStatsPossessionDefinitions, EachDefinitionGivesItsHandComputedShares) {
  // control: home t1-t5 (kept in flight), away t6-t7; t0 and t8 nobody's.
  const MatchStats control = Play(PossessionDefinition::kControl);
  EXPECT_DOUBLE_EQ(control.team[kHome].possession, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(control.team[kAway].possession, 2.0 / 7.0);
  // last_touch: home t1-t6 (touched in t1), away t7; t0 and t8 (both touch) nobody's.
  const MatchStats touch = Play(PossessionDefinition::kLastTouch);
  EXPECT_DOUBLE_EQ(touch.team[kHome].possession, 6.0 / 7.0);
  EXPECT_DOUBLE_EQ(touch.team[kAway].possession, 1.0 / 7.0);
  // nearest_team: home t1-t2, away t3-t7 (the ball in flight is nearer away 2); t0
  // and t8 tie.
  const MatchStats nearest = Play(PossessionDefinition::kNearestTeam);
  EXPECT_DOUBLE_EQ(nearest.team[kHome].possession, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(nearest.team[kAway].possession, 5.0 / 7.0);
  for (const MatchStats* m : {&control, &touch, &nearest}) EXPECT_EQ(m->ticks, 9);
}

TEST(MatchStatsPossessionDefinitions, NearestTeamNeedsNoControlDistance) {
  StatsConfig config;
  config.possession = PossessionDefinition::kNearestTeam;
  Script s(config);
  s.world.ball.pos = {-0.5, 0.0};  // 0.5 m from home 2, 1.5 m from away 2
  for (int i = 0; i < 4; ++i) s.Tick();
  EXPECT_DOUBLE_EQ(s.Result().team[kHome].possession, 1.0);
  EXPECT_DOUBLE_EQ(s.Result().team[kAway].possession, 0.0);
}

}  // namespace
}  // namespace pitchlab
