// principle: each field role's behaviour in each tactic, on scripted positions.
#include <gtest/gtest.h>

#include <cmath>

#include "strategies/principle/behaviours.h"
#include "strategies/principle/rule_guards.h"
#include "strategies/skills/ball.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab {
namespace {

using test::FarOpponents;
using test::ForwardSpeed;
using test::MakePrinciple;
using test::PlayForward;
using test::ScriptedView;

constexpr double kGoalLine = -1.1;

// Defense tactic, ball at (-0.4, 0.3): by fitness robot 1 is the active defender,
// robot 2 the passive defender, robots 3 and 4 the forwards.
TeamView DefenseView() {
  return ScriptedView(
      {-0.4, 0.3},
      {Vec2{-1.0, 0.0}, {-0.7, 0.1}, {-0.5, -0.3}, {-0.3, -0.7}, {-0.8, -0.7}},
      {Vec2{1.0, 0.0}, {-0.1, 0.35}, {-0.6, -0.5}, {0.5, 0.5}, {0.6, -0.4}});
}

TEST(PrincipleDefense, RolesOfTheScriptedView) {
  auto s = MakePrinciple();
  s->Decide(DefenseView());
  ASSERT_EQ(s->tactic(), Tactic::kDefense);
  EXPECT_EQ(s->roles()[1], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[2], Role::kPassiveDefender);
  EXPECT_EQ(s->roles()[3], Role::kSupporter);
  EXPECT_EQ(s->roles()[4], Role::kAttacker);
}

TEST(PrincipleDefense, ActiveDefenderHeadsToTheBall) {
  auto s = MakePrinciple();
  TeamView v = DefenseView();
  s->Decide(v);
  EXPECT_TRUE(s->plan()[1].goes_for_ball);
  EXPECT_EQ(s->ball_goer(), 1);
  EXPECT_EQ(s->plan()[1].target, v.ball.pos);  // a ball at rest is met where it is
  const double before = Distance(v.us[1].pos, v.ball.pos);
  v = PlayForward(*s, v, 45);
  EXPECT_LT(Distance(v.us[1].pos, v.ball.pos), before - 0.15);
}

TEST(PrincipleDefense, ActiveDefenderShootsIntoTheOffensiveZone) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = DefenseView();
  s->Decide(v);
  const Vec2 shot = DefenderShotTarget(v, s->roles(), p);
  // No forward is in the offensive zone yet: the attacker's waiting spot.
  EXPECT_EQ(shot, WaitingSpot(Role::kAttacker, p));
  EXPECT_GT(shot.x, p.halfway_x);
  // A forward in the offensive zone is passed to.
  v.us[3].pos = {0.3, -0.4};
  const Vec2 pass = DefenderShotTarget(v, s->roles(), p);
  EXPECT_EQ(pass, v.us[3].pos);

  // With possession, behind the ball and facing the target: it drives into the ball,
  // towards the target.
  const Vec2 u = (pass - v.ball.pos).Normalized();
  v.us[1].pos = v.ball.pos - u * 0.07;
  v.us[1].heading = std::atan2(u.y, u.x);
  v.tick = 1;
  s->Decide(v);
  ASSERT_TRUE(HasPossession(v, 1, p));
  const WheelCommand w = s->plan()[1].wheels;
  EXPECT_GT(ForwardSpeed(w), 1.0);
  EXPECT_NEAR(w.left, w.right, 0.5);
}

TEST(PrincipleDefense, PassiveDefenderCutsThePassToTheNearestOpponent) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = DefenseView();
  // Opponent 1 is nearest to the ball (the passer, left out); opponent 2 is the nearest
  // other one to the passive defender (robot 2 at (-0.5, -0.3)).
  s->Decide(v);
  EXPECT_EQ(MarkedOpponent(v, 2, -1, p), 2);
  const Vec2 opp = v.them[2].pos;
  const Vec2 expected = opp + (v.ball.pos - opp).Normalized() * p.passive_standoff;
  EXPECT_NEAR(s->plan()[2].target.x, expected.x, 1e-12);
  EXPECT_NEAR(s->plan()[2].target.y, expected.y, 1e-12);
  EXPECT_FALSE(s->plan()[2].goes_for_ball);
  // Played forward it ends between the opponent and the ball, clear of the opponent.
  double closest = 1e9;
  for (int k = 0; k < 150; ++k) {
    v = PlayForward(*s, v, 1);
    closest = std::min(closest, Distance(v.us[2].pos, opp));
  }
  const Vec2 pos = v.us[2].pos;
  EXPECT_LT(Distance(pos, expected), 0.04);
  const Vec2 seg = v.ball.pos - opp;
  const double along = (pos - opp).Dot(seg) / seg.SquaredNorm();
  EXPECT_GT(along, 0.0);
  EXPECT_LT(along, 1.0);
  EXPECT_GT(closest, v.robot_size);  // never ran into it
}

TEST(PrincipleDefense, PassiveDefenderKeepsItsOpponentWithinTheSwitchMargin) {
  const PrincipleParams p = DefaultPrincipleParams();
  TeamView v = DefenseView();
  // Another opponent only slightly nearer (within passive_switch_margin): no switch.
  v.them[3].pos = v.us[2].pos + (v.them[2].pos - v.us[2].pos).Normalized() *
                                    (Distance(v.them[2].pos, v.us[2].pos) - 0.02);
  EXPECT_EQ(MarkedOpponent(v, 2, -1, p), 3);
  EXPECT_EQ(MarkedOpponent(v, 2, 2, p), 2);
  // Much nearer: switch.
  v.them[3].pos = v.us[2].pos + Vec2{0.1, 0.0};
  ASSERT_LT(Distance(v.them[3].pos, v.us[2].pos) + p.passive_switch_margin,
            Distance(v.them[2].pos, v.us[2].pos));
  EXPECT_EQ(MarkedOpponent(v, 2, 2, p), 3);
}

TEST(PrincipleDefense, ForwardsWaitAtTheirSpotsInTheOpponentHalf) {
  const PrincipleParams p = DefaultPrincipleParams();
  const Vec2 att = WaitingSpot(Role::kAttacker, p);
  const Vec2 sup = WaitingSpot(Role::kSupporter, p);
  // Both in the opponent half, on opposite sides: between them they cover it.
  EXPECT_GT(att.x, p.halfway_x);
  EXPECT_GT(sup.x, p.halfway_x);
  EXPECT_LT(att.y * sup.y, 0.0);
  EXPECT_GT(Distance(att, sup), 0.5);

  auto s = MakePrinciple();
  TeamView v = DefenseView();
  v = PlayForward(*s, v, 360);
  ASSERT_EQ(s->tactic(), Tactic::kDefense);
  EXPECT_LT(Distance(v.us[4].pos, att), 0.03);  // robot 4: attacker
  EXPECT_LT(Distance(v.us[3].pos, sup), 0.03);  // robot 3: supporter
}

// Attack tactic, ball at (0.4, 0.3): robot 1 attacker, robot 2 supporter, robot 3
// active defender, robot 4 passive defender (by fitness).
TeamView AttackView() {
  return ScriptedView(
      {0.4, 0.3}, {Vec2{-1.0, 0.0}, {0.1, 0.2}, {0.1, -0.3}, {-0.4, 0.1}, {-0.7, -0.2}},
      {Vec2{1.0, 0.0}, {0.7, 0.5}, {0.7, -0.5}, {-0.3, 0.6}, {-0.3, -0.6}});
}

TEST(PrincipleAttack, RolesOfTheScriptedView) {
  auto s = MakePrinciple();
  s->Decide(AttackView());
  ASSERT_EQ(s->tactic(), Tactic::kAttack);
  EXPECT_EQ(s->roles()[1], Role::kAttacker);
  EXPECT_EQ(s->roles()[2], Role::kSupporter);
  EXPECT_EQ(s->roles()[3], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[4], Role::kPassiveDefender);
}

TEST(PrincipleAttack, DefendersHoldTheirLines) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = AttackView();
  const double active_x = kGoalLine + p.active_defense_line;
  const double passive_x = kGoalLine + p.passive_defense_line;
  EXPECT_GT(active_x, passive_x);  // active zone nearer the halfway line
  EXPECT_LT(active_x, p.halfway_x);
  v = PlayForward(*s, v, 300);
  ASSERT_EQ(s->tactic(), Tactic::kAttack);
  EXPECT_NEAR(v.us[3].pos.x, active_x, 0.03);
  EXPECT_NEAR(v.us[3].pos.y, 0.3, 0.03);  // follows the ball's y (within its reach)
  EXPECT_NEAR(v.us[4].pos.x, passive_x, 0.03);
  EXPECT_NEAR(v.us[4].pos.y, 0.3, 0.03);
  // Parallel to the goal line: the ball moves across, the line x stays.
  v.ball.pos = {0.4, -0.75};
  v = PlayForward(*s, v, 300);
  EXPECT_NEAR(v.us[3].pos.x, active_x, 0.03);
  EXPECT_NEAR(v.us[3].pos.y, -p.active_defense_reach, 0.03);
  EXPECT_NEAR(v.us[4].pos.x, passive_x, 0.03);
  EXPECT_NEAR(v.us[4].pos.y, -p.passive_defense_reach, 0.03);
}

TEST(PrincipleAttack, SupporterFollowsTheBallParallelToTheTouchline) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = AttackView();
  // Keep the attacker far from the supporter's path and the ball, so E8 does not fire:
  // the ball is at rest and the attacker goes for it.
  v = PlayForward(*s, v, 1);
  const double line_y = s->plan()[2].target.y;
  EXPECT_NEAR(line_y, -p.supporter_line_y, 1e-12);  // the side away from the ball
  for (double ball_x : {0.3, 0.6, 0.8}) {
    v.ball.pos.x = ball_x;
    s->Decide(v);
    ASSERT_EQ(s->roles()[2], Role::kSupporter);
    EXPECT_NEAR(s->plan()[2].target.y, line_y, 1e-12) << ball_x;
    EXPECT_NEAR(
        s->plan()[2].target.x,
        std::clamp(ball_x - p.supporter_x_offset, p.supporter_min_x, p.supporter_max_x),
        1e-12)
        << ball_x;
  }
  // Played forward it reaches its line and stays on it as the ball moves along x.
  v.ball.pos = {0.5, 0.3};
  v = PlayForward(*s, v, 240);
  EXPECT_NEAR(v.us[2].pos.y, line_y, 0.03);
  EXPECT_NEAR(v.us[2].pos.x, 0.5 - p.supporter_x_offset, 0.03);
  // The side changes only once the ball is clearly over the centre line (whoever is
  // the supporter by then: E8 may have swapped).
  auto supporter_y = [&] {
    return s->plan()[RobotWithRole(s->roles(), Role::kSupporter)].target.y;
  };
  v.ball.pos.y = -0.5 * p.supporter_side_hysteresis;
  s->Decide(v);
  EXPECT_NEAR(supporter_y(), line_y, 1e-12);
  v.ball.pos.y = -2.0 * p.supporter_side_hysteresis;
  s->Decide(v);
  EXPECT_NEAR(supporter_y(), -line_y, 1e-12);
}

TEST(PrincipleAttack, AttackerHeadsForTheBall) {
  auto s = MakePrinciple();
  TeamView v = AttackView();
  s->Decide(v);
  EXPECT_TRUE(s->plan()[1].goes_for_ball);
  EXPECT_EQ(s->ball_goer(), 1);
  // It lines up behind the ball (on the ball-goal line) and reaches it.
  double closest = 1e9;
  for (int k = 0; k < 120; ++k) {
    v = PlayForward(*s, v, 1);
    closest = std::min(closest, Distance(v.us[1].pos, v.ball.pos));
  }
  EXPECT_LT(closest, DefaultPrincipleParams().possession_distance);
}

TEST(PrincipleAttack, AttackerInterceptsARollingBall) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = AttackView();
  v.ball.vel = {0.0, -0.8};
  s->Decide(v);
  const Interception meet = PredictInterception(v, 1, p.skills);
  ASSERT_TRUE(meet.reachable);
  EXPECT_EQ(s->plan()[1].target, meet.point);
  EXPECT_LT(s->plan()[1].target.y, v.ball.pos.y);  // ahead of the rolling ball
}

TEST(PrincipleAttack, AttackerWithPossessionAndAlignedDrivesAtTheGoal) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = AttackView();
  const Vec2 goal{1.1, 0.0};
  const Vec2 u = (goal - v.ball.pos).Normalized();
  v.us[1].pos = v.ball.pos - u * 0.07;
  v.us[1].heading = std::atan2(u.y, u.x);
  s->Decide(v);
  ASSERT_EQ(s->roles()[1], Role::kAttacker);
  ASSERT_TRUE(HasPossession(v, 1, p));
  const WheelCommand w = s->plan()[1].wheels;
  EXPECT_GT(ForwardSpeed(w), 1.0);
  EXPECT_NEAR(w.left, w.right, 0.5);
  // Played forward (the ball stays put in this model) it drives along the ball-goal
  // line: its heading stays on it and it passes through the ball's spot.
  v = PlayForward(*s, v, 10);
  const Vec2 rel = v.us[1].pos - v.ball.pos;
  EXPECT_LT(std::abs(u.Cross(rel)), 0.02);
  EXPECT_GT(rel.Dot(u), -0.07);
}

TEST(PrincipleAttack, AttackerWithoutAlignmentLinesUpFirst) {
  const PrincipleParams p = DefaultPrincipleParams();
  auto s = MakePrinciple();
  TeamView v = AttackView();
  // In possession distance but on the goal side of the ball: it must not push the ball
  // back; it goes round.
  v.us[1].pos = v.ball.pos + Vec2{0.07, 0.0};
  s->Decide(v);
  ASSERT_TRUE(HasPossession(v, 1, p));
  double closest = 1e9;
  for (int k = 0; k < 30; ++k) {
    v = PlayForward(*s, v, 1);
    closest = std::min(closest, Distance(v.us[1].pos, v.ball.pos));
  }
  EXPECT_GT(closest, 0.05);
}

}  // namespace
}  // namespace pitchlab

namespace pitchlab {
namespace {

TEST(PrincipleBallPlay, ShotChoiceTakesALinedUpShot) {
  const PrincipleParams p = DefaultPrincipleParams();
  TeamView v = test::MakeView();
  v.ball.pos = {0.7, 0.1};
  v.them[0].pos = {1.05, 0.15};  // their goalkeeper, off the line of the shot below
  // Behind the ball on a line into the goal mouth: shoot along it, not at the centre.
  v.us[1].pos = {0.6, 0.12};
  const ShotChoice goal = GoalShot(v, p);
  const Vec2 through = (v.ball.pos - v.us[1].pos).Normalized();
  ASSERT_TRUE(OnTarget(*v.field, v.ball.pos, through, p.shot_margin));
  const Vec2 shot = ShotTarget(v, 1, v.ball.pos, goal);
  EXPECT_NEAR((shot - v.ball.pos).Normalized().x, through.x, 1e-12);
  EXPECT_NEAR((shot - v.ball.pos).Normalized().y, through.y, 1e-12);
  // The same line with their goalkeeper on it: blocked, so the goal centre.
  v.them[0].pos = {1.05, 0.03};
  ASSERT_EQ(TheirGoalkeeper(v), 0);
  EXPECT_EQ(ShotTarget(v, 1, v.ball.pos, GoalShot(v, p)), (Vec2{1.1, 0.0}));
  // A line past the post: the goal centre.
  v.us[1].pos = {0.6, 0.3};
  EXPECT_FALSE(OnTarget(*v.field, v.ball.pos, (v.ball.pos - v.us[1].pos).Normalized(),
                        p.shot_margin));
  EXPECT_EQ(ShotTarget(v, 1, v.ball.pos, goal), (Vec2{1.1, 0.0}));
  // Forward cones for clearances.
  EXPECT_TRUE(Forward({1.0, 0.0}, 0.5));
  EXPECT_TRUE(Forward(UnitFromAngle(0.49), 0.5));
  EXPECT_FALSE(Forward(UnitFromAngle(0.51), 0.5));
  EXPECT_FALSE(Forward({-1.0, 0.0}, 1.5));
}

TEST(PrincipleBallPlay, WalksRoundATeammateInTheWay) {
  const PrincipleParams p = DefaultPrincipleParams();
  TeamView v = test::MakeView();
  test::ClearOthers(v, 1);
  v.ball.pos = {0.3, 0.0};
  v.us[1] = BodyState{{0.0, 0.0}, 0.0, {}, 0.0};
  EXPECT_FALSE(TeammateInTheWay(v, 1, {1.0, 1.0}, p));
  v.us[2].pos = {0.1, 0.01};  // right in front of it
  EXPECT_TRUE(TeammateInTheWay(v, 1, {1.0, 1.0}, p));
  EXPECT_FALSE(TeammateInTheWay(v, 1, {-1.0, -1.0}, p));  // backing away from it
  const Intent intent = GoForBall(v, 1, GoalShot(v, p), p);
  EXPECT_TRUE(intent.goes_for_ball);
  EXPECT_EQ(intent.target, v.ball.pos);
  // It turns off the straight line instead of driving into its teammate.
  const WheelCommand straight = KickBall(v, 1, v.ball.pos, Vec2{1.1, 0.0}, p.skills);
  EXPECT_NE(intent.wheels.left - intent.wheels.right, straight.left - straight.right);
}

}  // namespace
}  // namespace pitchlab
