// zone: who owns which zone (lanes with hysteresis, the sweeper's zone behind), only
// the owner presses even when another robot is nearer to the ball, the others hold
// their home spots and the sweeper its line behind them.
#include "strategies/teams/zone.h"

#include <gtest/gtest.h>

#include "tests/strategies/teams/team_views.h"

namespace pitchlab {
namespace {

using test::DecideTicks;
using test::FarOpponents;
using test::MakeTeam;
using test::ScriptedView;

using Shape = std::array<Vec2, kRobotsPerTeam>;
const Shape kShape{
    Vec2{-1.05, 0.0}, {-0.2, 0.55}, {-0.35, 0.0}, {-0.2, -0.55}, {-0.7, 0.0}};

TEST(ZoneTest, EachZoneHasItsOwner) {
  auto s = MakeTeam<Zone>("zone");
  const TeamView v = ScriptedView({0, 0}, kShape, FarOpponents());
  EXPECT_EQ(s->ZoneOwner(v, {0.2, 0.6}, 0), 1);
  EXPECT_EQ(s->ZoneOwner(v, {0.2, 0.0}, 0), 2);
  EXPECT_EQ(s->ZoneOwner(v, {0.2, -0.6}, 0), 3);
  EXPECT_EQ(s->ZoneOwner(v, {-0.9, 0.5}, 0), 4);  // behind the line: the sweeper's
  EXPECT_EQ(s->ZoneOwner(v, {-0.9, -0.5}, 0), 4);
  EXPECT_EQ(s->ZoneOwner(v, {1.0, 0.7}, 0), 1);  // the lanes run to their goal line
}

TEST(ZoneTest, ZoneBordersHaveHysteresis) {
  auto s = MakeTeam<Zone>("zone");
  const TeamView v = ScriptedView({0, 0}, kShape, FarOpponents());
  EXPECT_EQ(s->ZoneOwner(v, {0.2, 0.28}, 1), 1);  // just over the border: kept
  EXPECT_EQ(s->ZoneOwner(v, {0.2, 0.28}, 0), 2);
  EXPECT_EQ(s->ZoneOwner(v, {0.2, 0.20}, 1), 2);  // clearly over: handed on
  // Sweeper's border at x = -1.1 + 0.55.
  EXPECT_EQ(s->ZoneOwner(v, {-0.52, 0.0}, 4), 4);
  EXPECT_EQ(s->ZoneOwner(v, {-0.45, 0.0}, 4), 2);
}

TEST(ZoneTest, OnlyTheOwnerPressesEvenWhenAnotherIsNearer) {
  auto s = MakeTeam<Zone>("zone");
  Shape us = kShape;
  us[2] = {0.25, 0.25};  // the centre player stands next to a ball in the left lane
  us[1] = {-0.3, 0.6};
  const TeamView v = ScriptedView({0.3, 0.4}, us, FarOpponents());
  DecideTicks(*s, v);
  EXPECT_EQ(s->owner(), 1);
  EXPECT_EQ(s->ball_goer(), 1);
  EXPECT_EQ(s->roles()[1], Zone::kPressing);
  for (int r : {2, 3}) {
    EXPECT_FALSE(s->plan()[r].goes_for_ball) << r;
    EXPECT_EQ(s->roles()[r], Zone::kHolding) << r;
    const Vec2 home = s->HomeSpot(v, r);
    EXPECT_NEAR(Distance(s->plan()[r].target, home), 0.0, 1e-12) << r;
  }
  // Home spots slide with the ball and keep their lanes.
  EXPECT_GT(s->HomeSpot(v, 1).y, 0.3);
  EXPECT_LT(s->HomeSpot(v, 3).y, -0.3);
  EXPECT_LT(s->HomeSpot(v, 1).x, 0.3);
}

TEST(ZoneTest, TheSweeperCoversBehindAndClearsItsZone) {
  auto s = MakeTeam<Zone>("zone");
  TeamView v = ScriptedView({0.2, 0.0}, kShape, FarOpponents());
  DecideTicks(*s, v);
  EXPECT_EQ(s->roles()[Zone::kSweeperRobot], Zone::kSweeper);
  const double line = s->SweeperLineX(v);
  for (int r = 1; r <= 3; ++r) EXPECT_LT(line, s->HomeSpot(v, r).x) << r;
  EXPECT_LT(line, -0.55);
  // A ball behind the line is the sweeper's.
  auto t = MakeTeam<Zone>("zone");
  v = ScriptedView({-0.75, 0.4}, kShape, FarOpponents());
  DecideTicks(*t, v);
  EXPECT_EQ(t->owner(), Zone::kSweeperRobot);
  EXPECT_EQ(t->ball_goer(), Zone::kSweeperRobot);
}

}  // namespace
}  // namespace pitchlab
