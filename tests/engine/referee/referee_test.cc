// Referee: rule priority, last touch and own goals, disallowed goals, restart states
// and Reset; plus the names of the call enums used in JSON output.
#include "engine/referee/referee.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::Scene;

// Puts the ball wholly inside the goal `team` attacks.
void BallIntoGoalAttackedBy(Scene& s, int team) {
  const Vec2 p = s.FromOpponentGoalLine(team, -0.05, 0.0);
  s.SetBall(p, p);
}

// Two robots of `team` (3 and 4) in the opponents' goal area.
void TwoAttackersInGoalArea(Scene& s, int team) {
  s.world.robots[team][3].pos = s.FromOpponentGoalLine(team, 0.07, 0.12);
  s.world.robots[team][4].pos = s.FromOpponentGoalLine(team, 0.07, -0.12);
}

void TwoDefendersInGoalArea(Scene& s, int team) {
  s.world.robots[team][0].pos = s.FromOwnGoalLine(team, 0.04, 0.2);
  s.world.robots[team][1].pos = s.FromOwnGoalLine(team, 0.04, -0.2);
}

// Observes the scene's tick `ticks` times, advancing the clock one tick each time.
std::optional<Call> Play(Referee& ref, Scene& s, int ticks) {
  std::optional<Call> call;
  for (int i = 0; i < ticks; ++i) {
    ++s.world.tick;
    s.world.time = s.world.tick * s.config.Dt();
    call = ref.Observe(s.Facts());
  }
  return call;
}

TEST(CallNamesTest, SnakeCaseAndDistinct) {
  EXPECT_STREQ(FoulKindName(FoulKind::kGoalAreaDefenders), "goal_area_defenders");
  EXPECT_STREQ(FoulKindName(FoulKind::kPenaltyAreaDefenders), "penalty_area_defenders");
  EXPECT_STREQ(FoulKindName(FoulKind::kGoalAreaAttackers), "goal_area_attackers");
  EXPECT_STREQ(FoulKindName(FoulKind::kGoalkeeperCharge), "goalkeeper_charge");
  EXPECT_STREQ(FoulKindName(FoulKind::kGoalkeeperHolding), "goalkeeper_holding");
  EXPECT_STREQ(CallKindName(CallKind::kDisallowedGoal), "disallowed_goal");
  EXPECT_STREQ(CallKindName(CallKind::kGoalAreaStalemate), "goal_area_stalemate");
  EXPECT_STREQ(CallKindName(CallKind::kFullTime), "full_time");
  EXPECT_STREQ(RestartKindName(RestartKind::kPenaltyKick), "penalty_kick");
  EXPECT_STREQ(RestartKindName(RestartKind::kKickOff), "kick_off");
  std::set<std::string> fouls, calls, restarts;
  for (int k = 0; k < static_cast<int>(FoulKind::kCount); ++k) {
    fouls.insert(FoulKindName(static_cast<FoulKind>(k)));
  }
  for (int k = 0; k <= static_cast<int>(CallKind::kFullTime); ++k) {
    calls.insert(CallKindName(static_cast<CallKind>(k)));
  }
  for (int k = 0; k <= static_cast<int>(RestartKind::kFreeBall); ++k) {
    restarts.insert(RestartKindName(static_cast<RestartKind>(k)));
  }
  EXPECT_EQ(fouls.size(), static_cast<size_t>(FoulKind::kCount));
  EXPECT_EQ(calls.size(), 8u);
  EXPECT_EQ(restarts.size(), 5u);
  EXPECT_EQ(fouls.count("unknown") + calls.count("unknown") + restarts.count("unknown"),
            0u);
}

TEST(RefereeTest, QuietPlayMakesNoCall) {
  Scene s(0);
  Referee ref(s.config);
  EXPECT_FALSE(Play(ref, s, 300).has_value());
}

TEST(RefereeTest, GoalIsAKickOffForTheConcedingTeam) {
  for (int half : {0, 1}) {
    Scene s(half);
    Referee ref(s.config);
    BallIntoGoalAttackedBy(s, kAway);
    const auto call = Play(ref, s, 1);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kGoal);
    EXPECT_EQ(call->team, kAway);
    EXPECT_EQ(call->restart, RestartKind::kKickOff);
    EXPECT_EQ(call->restart_team, kHome);
  }
}

TEST(RefereeTest, GoalOutranksTheConcedingTeamsFoul) {
  Scene s(0);
  Referee ref(s.config);
  TwoDefendersInGoalArea(s, kAway);  // an immediate foul by away...
  BallIntoGoalAttackedBy(s, kHome);  // ...in the tick home scores
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kGoal);
  EXPECT_EQ(call->team, kHome);
}

TEST(RefereeTest, FoulRestartFavoursTheOtherTeam) {
  Scene s(1);
  Referee ref(s.config);
  TwoDefendersInGoalArea(s, kHome);
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kFoul);
  EXPECT_EQ(call->team, kHome);
  EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
  EXPECT_EQ(call->restart_team, kAway);
}

TEST(RefereeTest, LowerRulesKeepCountingWhileAHigherOneFires) {
  Scene s(0);
  Referee ref(s.config);
  const int n = s.config.referee.area_persistence_ticks;
  TwoDefendersInGoalArea(s, kHome);  // called every tick (penalty kick)
  TwoAttackersInGoalArea(s, kAway);  // the same goal area: away attacks -x
  for (int tick = 1; tick <= n + 1; ++tick) {
    const auto call = Play(ref, s, 1);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->foul, FoulKind::kGoalAreaDefenders) << "tick " << tick;
  }
  // Home's defenders leave: away's attackers have long completed their window. Their
  // run restarted when it completed at tick n, so it is n ticks old again at 2n.
  s.Park();
  TwoAttackersInGoalArea(s, kAway);
  EXPECT_FALSE(Play(ref, s, n - 2).has_value());
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->foul, FoulKind::kGoalAreaAttackers);
  EXPECT_EQ(call->team, kAway);
}

TEST(RefereeTest, LastTouchFromBallTouches) {
  Scene s(0);
  Referee ref(s.config);
  EXPECT_EQ(ref.last_touch_team(), -1);
  s.ball_touch = {0b100, 0};
  Play(ref, s, 1);
  EXPECT_EQ(ref.last_touch_team(), kHome);
  s.ball_touch = {0, 0};
  Play(ref, s, 1);
  EXPECT_EQ(ref.last_touch_team(), kHome);  // no touch: unchanged
  // Both teams touch: the robot nearer to the ball decides.
  s.world.robots[kHome][2].pos = s.world.ball.pos + Vec2{0.06, 0.0};
  s.world.robots[kAway][1].pos = s.world.ball.pos + Vec2{-0.05, 0.0};
  s.ball_touch = {1u << 2, 1u << 1};
  Play(ref, s, 1);
  EXPECT_EQ(ref.last_touch_team(), kAway);
  s.world.robots[kHome][2].pos = s.world.ball.pos + Vec2{0.05, 0.0};
  s.world.robots[kAway][1].pos = s.world.ball.pos + Vec2{0.0, 0.06};
  Play(ref, s, 1);
  EXPECT_EQ(ref.last_touch_team(), kHome);
  // Exact tie: home.
  s.world.robots[kAway][1].pos = s.world.ball.pos + Vec2{-0.05, 0.0};
  s.ball_touch = {1u << 2, 1u << 1};
  Play(ref, s, 1);
  EXPECT_EQ(ref.last_touch_team(), kHome);
  ref.Reset();
  EXPECT_EQ(ref.last_touch_team(), -1);
}

TEST(RefereeTest, OwnGoalWhenTheDefenderTouchedLast) {
  for (int half : {0, 1}) {
    Scene s(half);
    Referee ref(s.config);
    s.ball_touch = {0, 1u << 3};  // away touches...
    Play(ref, s, 1);
    s.ball_touch = {0, 0};
    BallIntoGoalAttackedBy(s, kHome);  // ...and the ball ends in away's own goal
    const auto call = Play(ref, s, 1);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kGoal);
    EXPECT_EQ(call->team, kHome);
    EXPECT_TRUE(call->own_goal);
    EXPECT_EQ(call->restart_team, kAway);
  }
}

TEST(RefereeTest, GoalDuringItsOwnFoulIsDisallowed) {
  for (int half : {0, 1}) {
    Scene s(half);
    Referee ref(s.config);
    TwoAttackersInGoalArea(s, kHome);  // a violation, not yet persisted
    Play(ref, s, 3);
    BallIntoGoalAttackedBy(s, kHome);
    const auto call = Play(ref, s, 1);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kDisallowedGoal);
    EXPECT_EQ(call->team, kHome);
    EXPECT_EQ(call->foul, FoulKind::kGoalAreaAttackers);
    EXPECT_EQ(call->restart, RestartKind::kGoalKick);
    EXPECT_EQ(call->restart_team, kAway);
  }
}

TEST(RefereeTest, DisallowedGoalWindowBoundary) {
  const int window_ticks = 60;  // 1 s at 60 Hz, the default window
  for (int extra : {0, 1}) {
    Scene s(0);
    ASSERT_EQ(s.config.referee.disallowed_goal_window, 1.0);
    Referee ref(s.config);
    TwoAttackersInGoalArea(s, kAway);
    Play(ref, s, 2);  // last violation at tick 2
    s.Park();
    Play(ref, s, window_ticks - 1 + extra);
    BallIntoGoalAttackedBy(s, kAway);
    const auto call = Play(ref, s, 1);  // the goal at tick 2 + 60 + extra
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, extra == 0 ? CallKind::kDisallowedGoal : CallKind::kGoal)
        << "goal " << window_ticks + extra << " ticks after the violation";
    EXPECT_EQ(call->team, kAway);
  }
}

TEST(RefereeTest, AGoalDuringTheAttackersFoulIsDisallowedWhoeverTouchedLast) {
  Scene s(1);
  Referee ref(s.config);
  TwoAttackersInGoalArea(s, kAway);  // away violates at home's goal...
  s.ball_touch = {1u, 0};            // ...home touches last...
  Play(ref, s, 1);
  s.ball_touch = {0, 0};
  BallIntoGoalAttackedBy(s, kAway);  // ...into its own goal: credited to away
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kDisallowedGoal);
  EXPECT_FALSE(call->own_goal);
  EXPECT_EQ(call->team, kAway);
  EXPECT_EQ(call->foul, FoulKind::kGoalAreaAttackers);
  EXPECT_EQ(call->restart_team, kHome);
}

TEST(RefereeTest, AFoulOfTheConcedingTeamNeverCancelsAGoalAgainstIt) {
  for (bool own_goal : {false, true}) {
    Scene s(0);
    Referee ref(s.config);
    // Home crowds its own penalty area (a violation, not yet persisted)...
    for (int r = 1; r < 5; ++r) {
      s.world.robots[kHome][r].pos = s.FromOwnGoalLine(kHome, 0.25, -0.3 + 0.2 * r);
    }
    s.ball_touch = {static_cast<std::uint8_t>(own_goal ? 1u << 1 : 0u),
                    static_cast<std::uint8_t>(own_goal ? 0u : 1u << 2)};
    Play(ref, s, 1);
    s.ball_touch = {0, 0};
    BallIntoGoalAttackedBy(s, kAway);  // ...and concedes
    const auto call = Play(ref, s, 1);
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kGoal) << "own goal " << own_goal;
    EXPECT_EQ(call->team, kAway);
    EXPECT_EQ(call->own_goal, own_goal);
  }
}

// The league's own example: the attacker pushes the goalkeeper, through the ball, into
// the goal. The keeper touches the ball last, so without the rule this would be the
// keeper's own goal.
TEST(RefereeTest, AGoalPushedInThroughTheGoalkeeperIsDisallowedNotAnOwnGoal) {
  for (int half : {0, 1}) {
    for (int keeper_team : {kHome, kAway}) {
      Scene s(half);
      Referee ref(s.config);
      const int attacker = Opponent(keeper_team);
      s.world.robots[keeper_team][0].pos = s.FromOwnGoalLine(keeper_team, 0.05, 0.0);
      const Vec2 ball = s.FromOwnGoalLine(keeper_team, 0.109, 0.0);
      s.SetBall(ball, ball + Vec2{0.001, 0.0});
      s.world.robots[attacker][1].pos = s.FromOwnGoalLine(keeper_team, 0.168, 0.0);
      s.ball_touch[keeper_team] = 1u;
      s.ball_touch[attacker] = 1u << 1;
      Play(ref, s, 6);  // six ticks of pressing (a push from the fifth): not yet a call
      s.ball_touch[attacker] = 0;  // the keeper, pushed back, takes the ball in
      BallIntoGoalAttackedBy(s, attacker);
      const auto call = Play(ref, s, 1);
      ASSERT_TRUE(call.has_value());
      EXPECT_EQ(call->kind, CallKind::kDisallowedGoal)
          << "half " << half << " keeper " << keeper_team;
      EXPECT_EQ(call->team, attacker);
      EXPECT_FALSE(call->own_goal);
      EXPECT_EQ(call->foul, FoulKind::kGoalkeeperCharge);
      EXPECT_EQ(call->restart, RestartKind::kGoalKick);
      EXPECT_EQ(call->restart_team, keeper_team);
    }
  }
}

TEST(RefereeTest, AGoalkeeperHoldingTheBallStillGivesAPenaltyNotAGoalKick) {
  for (bool keeper_near : {true, false}) {
    Scene s(0);
    Referee ref(s.config);
    const Vec2 ball = s.FromOwnGoalLine(kAway, 0.10, 0.05);
    s.SetBall(ball, ball);
    s.world.robots[kAway][0].pos =
        s.FromOwnGoalLine(kAway, keeper_near ? 0.04 : 0.10, keeper_near ? 0.05 : 0.25);
    // 10 s of a still ball is the stalemate's time; the hold must last longer.
    const int stalemate_ticks = 600;
    std::optional<Call> call;
    int tick = 0;
    while (!call && tick < 700) {
      call = Play(ref, s, 1);
      ++tick;
    }
    ASSERT_TRUE(call.has_value());
    if (keeper_near) {
      EXPECT_EQ(tick, stalemate_ticks + 1);
      EXPECT_EQ(call->kind, CallKind::kFoul);
      EXPECT_EQ(call->team, kAway);
      EXPECT_EQ(call->foul, FoulKind::kGoalkeeperHolding);
      EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
      EXPECT_EQ(call->restart_team, kHome);
    } else {
      EXPECT_EQ(tick, stalemate_ticks);
      EXPECT_EQ(call->kind, CallKind::kGoalAreaStalemate);
      EXPECT_EQ(call->restart, RestartKind::kGoalKick);
      EXPECT_EQ(call->restart_team, kAway);
    }
  }
}

TEST(RefereeTest, DisallowedGoalTakesTheHighestPriorityViolation) {
  Scene s(0);
  Referee ref(s.config);
  // Home both crowds its own penalty area (a penalty-kick foul, higher priority) and
  // charges away's goalkeeper in its goal area (a goal-kick foul) as it scores.
  for (int r = 0; r < 4; ++r) {
    s.world.robots[kHome][r].pos = s.FromOwnGoalLine(kHome, 0.25, -0.3 + 0.2 * r);
  }
  s.world.robots[kAway][0].pos = s.FromOwnGoalLine(kAway, 0.05, 0.1);
  s.world.robots[kHome][4].pos = s.FromOwnGoalLine(kAway, 0.126, 0.1);
  s.goalkeeper_contacts[kAway] = 1u << 4;
  BallIntoGoalAttackedBy(s, kHome);
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kDisallowedGoal);
  EXPECT_EQ(call->team, kHome);
  EXPECT_EQ(call->foul, FoulKind::kPenaltyAreaDefenders);
  EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
  EXPECT_EQ(call->restart_team, kAway);

  // Without the crowd, the same goal is disallowed for the charge.
  Scene t(0);
  Referee ref2(t.config);
  t.world.robots[kAway][0].pos = t.FromOwnGoalLine(kAway, 0.05, 0.1);
  t.world.robots[kHome][4].pos = t.FromOwnGoalLine(kAway, 0.126, 0.1);
  t.goalkeeper_contacts[kAway] = 1u << 4;
  BallIntoGoalAttackedBy(t, kHome);
  const auto charge = Play(ref2, t, 1);
  ASSERT_TRUE(charge.has_value());
  EXPECT_EQ(charge->kind, CallKind::kDisallowedGoal);
  EXPECT_EQ(charge->foul, FoulKind::kGoalkeeperCharge);
  EXPECT_EQ(charge->restart, RestartKind::kGoalKick);
  EXPECT_EQ(charge->restart_team, kAway);
}

TEST(RefereeTest, RestartStatesOnlyWatchGoals) {
  Scene s(0);
  Referee ref(s.config);
  s.world.game_state = GameState::kGoalKick;
  TwoDefendersInGoalArea(s, kHome);
  EXPECT_FALSE(Play(ref, s, 30).has_value());
  s.world.game_state = GameState::kPlay;
  const auto foul = Play(ref, s, 1);
  ASSERT_TRUE(foul.has_value());
  EXPECT_EQ(foul->kind, CallKind::kFoul);

  Scene g(0);
  Referee ref2(g.config);
  g.world.game_state = GameState::kPlaceKick;
  BallIntoGoalAttackedBy(g, kHome);
  const auto goal = Play(ref2, g, 1);
  ASSERT_TRUE(goal.has_value());
  EXPECT_EQ(goal->kind, CallKind::kGoal);
}

TEST(RefereeTest, ResetForgetsViolationsAndCounters) {
  Scene s(0);
  Referee ref(s.config);
  const int n = s.config.referee.area_persistence_ticks;
  TwoAttackersInGoalArea(s, kHome);
  EXPECT_FALSE(Play(ref, s, n - 1).has_value());
  ref.Reset();
  EXPECT_FALSE(Play(ref, s, n - 1).has_value());  // the window started again
  EXPECT_TRUE(Play(ref, s, 1).has_value());
  ref.Reset();
  s.Park();
  BallIntoGoalAttackedBy(s, kHome);  // the earlier violation no longer disallows
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kGoal);
}

TEST(RefereeTest, StalemateAfterTenStillSeconds) {
  Scene s(1);
  Referee ref(s.config);
  s.SetBall({-0.3, 0.6}, {-0.3, 0.6});
  EXPECT_FALSE(Play(ref, s, 599).has_value());
  const auto call = Play(ref, s, 1);
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kFreeBall);
  EXPECT_EQ(call->restart, RestartKind::kFreeBall);
  EXPECT_EQ(call->restart_team, -1);
}

TEST(RefereeTest, RejectsNullFactsAndBadWindow) {
  MatchConfig config;
  Referee ref(config);
  EXPECT_THROW(ref.Observe(TickFacts{}), std::invalid_argument);
  config.referee.disallowed_goal_window = -1.0;
  EXPECT_THROW(Referee{config}, std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
