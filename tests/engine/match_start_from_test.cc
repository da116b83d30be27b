// Match::StartFrom (engine/match.h): a match started from a given state begins with a
// referee that remembers nothing -- unlike SetWorldState, the test hook, which keeps a
// pending foul run -- and with the kick-off of the team asked for.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "engine/match.h"
#include "engine/referee/rule_util.h"
#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::ScriptedTeam;

// Play on; two home robots in the away goal area (a goal_area_attackers violation that
// is called after area_persistence_ticks); ball still in midfield.
WorldState Violation(const MatchConfig& config, const WorldState& base) {
  WorldState s = base;
  s.game_state = GameState::kPlay;
  s.restart_team = -1;
  const double x = config.field.HalfLength() - 0.07;  // the away goal area in half 0
  s.robots[kHome][3].pos = {x, 0.12};
  s.robots[kHome][4].pos = {x, -0.12};
  for (auto& team : s.robots) {
    for (BodyState& b : team) b.vel = {}, b.angular_vel = 0.0;
  }
  s.ball.pos = {0.0, -0.5};
  s.ball.vel = {};
  return s;
}

// Ticks until the first call (1-based), at most `limit`; 0 if none.
int TicksToCall(Match& m, int limit) {
  for (int i = 1; i <= limit; ++i) {
    m.Step();
    if (m.last_call()) return i;
  }
  return 0;
}

TEST(MatchStartFrom, TheRefereeStartsWithNoMemory) {
  const MatchConfig config;
  const int n = config.referee.area_persistence_ticks;
  ScriptedTeam home, away;
  // Through the test hook the run goes on: n - 1 ticks, then the state again.
  {
    Match m(config, home, away, 3);
    m.SetWorldState(Violation(config, m.world()));
    ASSERT_EQ(TicksToCall(m, n - 1), 0);
    m.SetWorldState(Violation(config, m.world()));
    EXPECT_EQ(TicksToCall(m, 1), 1) << "SetWorldState keeps the referee's run";
  }
  // StartFrom forgets it: the full window again.
  Match m(config, home, away, 3);
  m.SetWorldState(Violation(config, m.world()));
  ASSERT_EQ(TicksToCall(m, n - 1), 0);
  m.StartFrom(Violation(config, m.world()), std::nullopt);
  EXPECT_EQ(m.world().game_state, GameState::kPlay);
  EXPECT_EQ(TicksToCall(m, n), n);
  ASSERT_TRUE(m.last_call().has_value());
  EXPECT_EQ(m.last_call()->rule, CallRule::kGoalAreaAttackers);
  EXPECT_EQ(m.last_call()->restart, RestartKind::kGoalKick);
  EXPECT_EQ(m.last_call()->restart_team, kAway);
}

TEST(MatchStartFrom, StatisticsHashAndReplayStartAgain) {
  const MatchConfig config;
  ScriptedTeam home, away;
  Match a(config, home, away, 3);
  a.RecordReplay(true);
  for (int i = 0; i < 30; ++i) a.Step();
  const WorldState s = Violation(config, a.world());
  a.StartFrom(s, std::nullopt);
  Match b(config, home, away, 3);
  b.RecordReplay(true);
  b.StartFrom(s, std::nullopt);
  for (int i = 0; i < 40; ++i) {
    a.Step();
    b.Step();
  }
  EXPECT_EQ(a.Result().hash, b.Result().hash);
  EXPECT_EQ(a.Result().stats.ticks, 40);
  EXPECT_EQ(a.TakeReplay().ticks, b.TakeReplay().ticks);
}

TEST(MatchStartFrom, KickOffForTheTeamAskedFor) {
  const MatchConfig config;
  ScriptedTeam home, away;
  Match m(config, home, away, 3);
  m.StartFrom(m.world(), kAway);
  EXPECT_EQ(m.world().game_state, GameState::kPlaceKick);
  EXPECT_EQ(m.world().restart_team, kAway);
  EXPECT_NEAR(m.world().ball.pos.x, 0.0, 1e-12);
  EXPECT_THROW(m.StartFrom(m.world(), 2), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
