// The fira profile's rules (engine/referee/fira_*_rule.h, fira_areas.h; RULES.md, The
// fira profile) on scripted ticks: each official rule fires on the tick its condition
// holds, with the official call, and a control beside it that must not fire.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/referee/fira_areas.h"
#include "engine/referee/fira_goal_kick_rule.h"
#include "engine/referee/fira_penalty_rule.h"
#include "engine/referee/fira_stalemate_rule.h"
#include "engine/referee/goal_rule.h"
#include "engine/referee/referee.h"
#include "engine/referee/restart_placement.h"
#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::FirstCallTick;
using testing::Scene;

TEST(FiraGoal, TheBallWhollyInsideTheBoxWithTheOfficialLowerEdge) {
  const FieldGeometry f;
  const double r = 0.02135, x = f.HalfLength() + 0.07;
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {x, 0.0}, r), 1);
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {-x, 0.0}, r), -1);
  // The upper edge is moved in by the radius...
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {x, 0.2 - r - 0.001}, r), 1);
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {x, 0.2 - r + 0.001}, r), 0);
  // ...the lower one out (the official code's asymmetry): a centre below the post line
  // still counts, where the laws' test does not.
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {x, -0.2 - r + 0.001}, r), 1);
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {x, -0.2 - r - 0.001}, r), 0);
  EXPECT_EQ(GoalRule::GoalEntered(f, {x, -0.2 - r + 0.001}, r), 0);
  // Wholly beyond the line, and not against the back of the box.
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {f.HalfLength() + r - 0.001, 0.0}, r), 0);
  EXPECT_EQ(GoalRule::FiraGoalEntered(f, {f.HalfLength() + r + 0.001, 0.0}, r), 1);
  EXPECT_EQ(
      GoalRule::FiraGoalEntered(f, {f.HalfLength() + f.goal_depth - r + 0.001, 0.0}, r),
      0);
}

TEST(FiraAreas, AreasReachToTheBackOfTheGoalAndCountCentres) {
  const FieldGeometry f;
  const Rect goal_area = FiraGoalArea(f, 1);
  EXPECT_DOUBLE_EQ(goal_area.min_x, f.HalfLength() - f.goal_area_depth);
  EXPECT_DOUBLE_EQ(goal_area.max_x, f.HalfLength() + f.goal_depth);
  EXPECT_TRUE(FiraInside(goal_area, {f.HalfLength() + 0.1, 0.0}));  // inside the goal
  // Strict: on the front line is outside.
  EXPECT_FALSE(FiraInside(goal_area, {f.HalfLength() - f.goal_area_depth, 0.0}));
  const Rect penalty_area = FiraPenaltyArea(f, -1);
  EXPECT_DOUBLE_EQ(penalty_area.min_x, -(f.HalfLength() + f.goal_depth));
  EXPECT_DOUBLE_EQ(penalty_area.max_x, -(f.HalfLength() - f.penalty_area_depth));
  EXPECT_DOUBLE_EQ(penalty_area.max_y, 0.5 * f.penalty_area_width);
}

TEST(FiraAreas, SquaresTouchAtTheOfficialSize) {
  BodyState a, b;
  b.pos = {kFiraRobotSquare - 0.0005, 0.0};
  EXPECT_TRUE(FiraSquaresTouch(a, b));
  b.pos = {kFiraRobotSquare + 0.0005, 0.0};
  EXPECT_FALSE(FiraSquaresTouch(a, b));
  // Turned 45 degrees, a corner reaches half a diagonal out.
  b.heading = 0.25 * kPi;
  const double reach = 0.5 * kFiraRobotSquare * (1.0 + std::sqrt(2.0));
  b.pos = {reach - 0.0005, 0.0};
  EXPECT_TRUE(FiraSquaresTouch(a, b));
  b.pos = {reach + 0.0005, 0.0};
  EXPECT_FALSE(FiraSquaresTouch(a, b));
  // One square a quarter turn around is the same square.
  b.heading = 0.5 * kPi;
  b.pos = {kFiraRobotSquare - 0.0005, 0.01};
  EXPECT_TRUE(FiraSquaresTouch(a, b));
}

TEST(FiraGoalkeepers, TheRobotInTheGoalAreaThePreviousOneKept) {
  Scene s(0);
  FiraGoalkeepers keepers;
  keepers.Observe(s.world, s.config.field);
  EXPECT_EQ(keepers.of(kHome), -1);  // nobody in the goal area: no keeper
  s.world.robots[kHome][1].pos = s.FromOwnGoalLine(kHome, 0.05, 0.1);
  s.world.robots[kHome][3].pos = s.FromOwnGoalLine(kHome, 0.05, -0.1);
  keepers.Observe(s.world, s.config.field);
  EXPECT_EQ(keepers.of(kHome), 3);  // the highest index
  s.world.robots[kHome][4].pos = s.FromOwnGoalLine(kHome, 0.05, 0.0);
  keepers.Observe(s.world, s.config.field);
  EXPECT_EQ(keepers.of(kHome), 3);  // still there: kept
  s.world.robots[kHome][3].pos = s.FromOwnGoalLine(kHome, 0.5, 0.0);
  keepers.Observe(s.world, s.config.field);
  EXPECT_EQ(keepers.of(kHome), 4);
  EXPECT_EQ(keepers.of(kAway), -1);
}

// Four `team` robots (0-3) in its own penalty area, outside its goal area.
void FourInOwnPenaltyArea(Scene& s, int team) {
  for (int r = 0; r < 4; ++r)
    s.world.robots[team][r].pos = s.FromOwnGoalLine(team, 0.25, -0.3 + 0.2 * r);
}

TEST(FiraPenalty, FourDefendersInTheirPenaltyAreaWhileTheBallIsInTheirHalf) {
  for (const int half : {0, 1}) {
    for (const int team : {kHome, kAway}) {
      Scene s(half);
      FourInOwnPenaltyArea(s, team);
      s.SetBall({s.OwnX(team, 0.3), 0.0}, {s.OwnX(team, 0.31), 0.0});
      FiraPenaltyRule rule;
      const auto call = rule.Observe(s.Facts());
      ASSERT_TRUE(call.has_value()) << half << " " << team;
      EXPECT_EQ(call->team, team);
      EXPECT_EQ(call->foul, FoulKind::kPenaltyAreaDefenders);
      EXPECT_EQ(call->rule, CallRule::kPenaltyAreaDefenders);
      EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
      EXPECT_EQ(call->restart_team, Opponent(team));
      // The control: the ball in the other half -- nothing.
      s.SetBall({-s.OwnX(team, 0.3), 0.0}, {-s.OwnX(team, 0.31), 0.0});
      EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
      // Three are allowed.
      s.SetBall({s.OwnX(team, 0.3), 0.0}, {s.OwnX(team, 0.31), 0.0});
      s.world.robots[team][3].pos = {s.OwnX(team, 0.3), 0.5};
      EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
    }
  }
}

TEST(FiraPenalty, TwoInTheGoalAreaByTheirCentres) {
  Scene s(0);
  FiraPenaltyRule rule;
  s.SetBall({s.OwnX(kAway, 0.2), 0.0}, {s.OwnX(kAway, 0.21), 0.0});
  s.world.robots[kAway][0].pos = s.FromOwnGoalLine(kAway, 0.05, 0.0);
  // A body over the front line with its centre outside is not in (the control).
  s.world.robots[kAway][2].pos = s.FromOwnGoalLine(kAway, 0.16, 0.1);
  EXPECT_EQ(FirstCallTick(rule, s, 1), 0);
  // Inside the goal box behind the line counts: the area reaches the back of the goal.
  s.world.robots[kAway][2].pos = s.FromOwnGoalLine(kAway, -0.08, 0.1);
  const auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kAway);
  EXPECT_EQ(call->foul, FoulKind::kGoalAreaDefenders);
  EXPECT_EQ(call->rule, CallRule::kGoalAreaDefenders);
  EXPECT_EQ(call->restart_team, kHome);
}

TEST(FiraPenalty, ABallOnTheHalfwayLineIsInTheMinusXHalf) {
  // The official test is ball.x > 0 for the +x half, so x = 0 is the -x half's.
  Scene s(0);  // home defends -x in the first half
  FiraPenaltyRule rule;
  FourInOwnPenaltyArea(s, kHome);
  s.SetBall({0.0, 0.0}, {0.0, 0.01});
  const auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kHome);
  Scene t(0);
  FourInOwnPenaltyArea(t, kAway);  // away defends +x: not its half
  t.SetBall({0.0, 0.0}, {0.0, 0.01});
  EXPECT_FALSE(rule.Observe(t.Facts()).has_value());
}

// Scene with away's goalkeeper (robot 0) in its goal area and the ball in its penalty
// area (first half: away defends +x); home attacks it.
void KeeperAndBall(Scene& s) {
  s.world.robots[kAway][0].pos = s.FromOwnGoalLine(kAway, 0.05, 0.0);
  s.SetBall(s.FromOwnGoalLine(kAway, 0.25, 0.2), s.FromOwnGoalLine(kAway, 0.26, 0.2));
}

TEST(FiraGoalKick, AnAttackerTouchingTheGoalkeeperOnTheFirstTick) {
  Scene s(0);
  KeeperAndBall(s);
  FiraGoalKickRule rule;
  const Vec2 keeper = s.world.robots[kAway][0].pos;
  // 2 mm short of touching: the control.
  s.world.robots[kHome][2].pos = {keeper.x - kFiraRobotSquare - 0.002, keeper.y};
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  s.world.robots[kHome][2].pos = {keeper.x - kFiraRobotSquare + 0.001, keeper.y};
  const auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->team, kHome);
  EXPECT_EQ(call->foul, FoulKind::kGoalkeeperCharge);
  EXPECT_EQ(call->rule, CallRule::kGoalkeeperContact);
  EXPECT_EQ(call->restart, RestartKind::kGoalKick);
  EXPECT_EQ(call->restart_team, kAway);
  // The same contact with the ball outside the penalty area: play on.
  s.SetBall({0.2, -0.4}, {0.21, -0.4});
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
}

TEST(FiraGoalKick, ContactWithARobotThatIsNotTheGoalkeeperIsNotCalled) {
  Scene s(0);
  KeeperAndBall(s);
  FiraGoalKickRule rule;
  // Away robot 3 in front of the goal area: the keeper is robot 0 (alone in the area).
  s.world.robots[kAway][3].pos = s.FromOwnGoalLine(kAway, 0.3, -0.25);
  const Vec2 p = s.world.robots[kAway][3].pos;
  s.world.robots[kHome][1].pos = {p.x - kFiraRobotSquare + 0.001, p.y};
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());
  EXPECT_EQ(rule.goalkeepers().of(kAway), 0);
}

TEST(FiraGoalKick, CrowdingAttackers) {
  Scene s(0);
  KeeperAndBall(s);
  FiraGoalKickRule rule;
  for (int r = 1; r <= 3; ++r)
    s.world.robots[kHome][r].pos = s.FromOwnGoalLine(kAway, 0.28, -0.3 + 0.15 * r);
  EXPECT_FALSE(rule.Observe(s.Facts()).has_value());  // three: allowed
  s.world.robots[kHome][4].pos = s.FromOwnGoalLine(kAway, 0.2, -0.35);
  auto call = rule.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->rule, CallRule::kPenaltyAreaAttackers);
  EXPECT_EQ(call->foul, FoulKind::kGoalAreaAttackers);
  EXPECT_EQ(call->restart_team, kAway);
  Scene t(0);
  KeeperAndBall(t);
  t.world.robots[kHome][1].pos = t.FromOwnGoalLine(kAway, 0.05, 0.18);
  EXPECT_FALSE(rule.Observe(t.Facts()).has_value());  // one in the goal area
  t.world.robots[kHome][2].pos = t.FromOwnGoalLine(kAway, 0.05, -0.18);
  call = rule.Observe(t.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->rule, CallRule::kGoalAreaAttackers);
}

TEST(FiraStalemate, TenSecondsWithinReachIsAFreeBallAnywhere) {
  for (const bool in_goal_area : {false, true}) {
    Scene s(0);
    FiraStalemateRule rule(s.config.referee);
    const Vec2 ball = in_goal_area ? s.FromOwnGoalLine(kHome, 0.05, 0.0) : Vec2{0.3, 0.2};
    s.SetBall(ball, ball);
    const int span = 600;  // 10 s at 60 Hz
    EXPECT_EQ(FirstCallTick(rule, s, span - 1), 0);
    const auto call = rule.Observe(s.Facts());
    ASSERT_TRUE(call.has_value());
    EXPECT_EQ(call->kind, CallKind::kFreeBall);  // no goal kick in a goal area
    EXPECT_EQ(call->rule, CallRule::kStalemate);
    EXPECT_EQ(call->restart, RestartKind::kFreeBall);
    EXPECT_EQ(call->spot, ball);
    EXPECT_EQ(rule.kept(), 0u);  // forgotten after the call
  }
}

TEST(FiraStalemate, APositionOutOfReachInTheWindowHoldsItOff) {
  Scene s(0);
  FiraStalemateRule rule(s.config.referee);
  // Creeping 0.1 mm a tick: 6 cm in 10 s, all within 11.8 cm -> called.
  Vec2 ball{0.3, 0.2};
  int called = 0;
  for (int tick = 1; tick <= 600 && called == 0; ++tick) {
    s.SetBall(ball, ball);
    if (rule.Observe(s.Facts())) called = tick;
    ball.x += 0.0001;
  }
  EXPECT_EQ(called, 600);
  // The control: creeping 0.25 mm a tick, 15 cm in 10 s -- the oldest is out of reach.
  FiraStalemateRule slow(s.config.referee);
  ball = {0.3, 0.2};
  for (int tick = 1; tick <= 900; ++tick) {
    s.SetBall(ball, ball);
    ASSERT_FALSE(slow.Observe(s.Facts()).has_value()) << tick;
    ball.x += 0.00025;
  }
}

TEST(FiraReferee, TheFirstRuleInTheOfficialOrderMakesTheCallAndNoGoalIsDisallowed) {
  Scene s(0);
  s.config.referee.profile = RefereeProfile::kFira;
  // Home: 4 in its penalty area (a penalty while the ball is in its half) and away: 2
  // attackers in that goal area (a goal kick): the penalty comes first.
  FourInOwnPenaltyArea(s, kHome);
  s.world.robots[kAway][1].pos = s.FromOwnGoalLine(kHome, 0.05, 0.15);
  s.world.robots[kAway][2].pos = s.FromOwnGoalLine(kHome, 0.05, -0.15);
  s.SetBall(s.FromOwnGoalLine(kHome, 0.2, 0.0), s.FromOwnGoalLine(kHome, 0.21, 0.0));
  Referee fira(s.config);
  auto call = fira.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->restart, RestartKind::kPenaltyKick);
  EXPECT_EQ(call->team, kHome);
  // Now the ball is in home's goal with those attackers in its goal area: under fira a
  // goal; the laws disallow it (a goal within 1 s of the scorer's own violation).
  s.SetBall({-(s.config.field.HalfLength() + 0.07), 0.0},
            {-(s.config.field.HalfLength() + 0.05), 0.0});
  Referee fira2(s.config);
  call = fira2.Observe(s.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kGoal);
  EXPECT_EQ(call->team, kAway);
  Scene l(0);
  for (int r = 1; r <= 2; ++r)
    l.world.robots[kAway][r].pos = s.world.robots[kAway][r].pos;
  l.SetBall(s.world.ball.pos, s.ball_prev);
  Referee laws(l.config);
  call = laws.Observe(l.Facts());
  ASSERT_TRUE(call.has_value());
  EXPECT_EQ(call->kind, CallKind::kDisallowedGoal);
}

TEST(FiraReferee, EveryRestartPlacementPassesTheOfficialChecksOnItsFirstTick) {
  // pitchlab places for the teams under both profiles (RULES.md, The fira profile):
  // no placement may hand the official referee a penalty or goal kick at once.
  std::vector<Call> calls;
  for (const int team : {kHome, kAway}) {
    for (const RestartKind k :
         {RestartKind::kKickOff, RestartKind::kPenaltyKick, RestartKind::kGoalKick}) {
      Call c;
      c.restart = k;
      c.restart_team = team;
      calls.push_back(c);
    }
  }
  for (const Vec2 where :
       {Vec2{0.5, 0.5}, Vec2{0.5, -0.5}, Vec2{-0.5, 0.5}, Vec2{-0.5, -0.5}}) {
    Call c;
    c.kind = CallKind::kFreeBall;
    c.restart = RestartKind::kFreeBall;
    c.spot = where;
    calls.push_back(c);
  }
  for (const int half : {0, 1}) {
    for (const Call& c : calls) {
      Scene s(half);
      s.config.referee.profile = RefereeProfile::kFira;
      PlaceForRestart(c, s.config, s.world);
      s.HoldBall();
      FiraPenaltyRule penalty;
      FiraGoalKickRule goal_kick;
      const std::string what = std::string(RestartKindName(c.restart)) + " for " +
                               std::to_string(c.restart_team) + ", half " +
                               std::to_string(half);
      EXPECT_FALSE(penalty.Observe(s.Facts()).has_value()) << what;
      EXPECT_FALSE(goal_kick.Observe(s.Facts()).has_value()) << what;
    }
  }
}

}  // namespace
}  // namespace pitchlab
