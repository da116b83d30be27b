// principle: the fitness, the paper's two role tables, the tactic hysteresis and E8.
#include <gtest/gtest.h>

#include <cmath>

#include "strategies/principle/role_assignment.h"
#include "strategies/principle/tactic.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab {
namespace {

using test::DecideOn;
using test::FarOpponents;
using test::MakePrinciple;
using test::ScriptedView;

// The opponents' goal centre in the team frame of the mirosot field.
constexpr Vec2 kGoal{1.1, 0.0};

// f written out by hand: k1 * |ball - p| + (1 - k1) * |goal - p|.
double HandFitness(Vec2 p, Vec2 ball, double k1) {
  return k1 * std::hypot(ball.x - p.x, ball.y - p.y) +
         (1.0 - k1) * std::hypot(kGoal.x - p.x, kGoal.y - p.y);
}

TEST(PrincipleRoles, FitnessMatchesTheFormula) {
  // |ball - p| = 0.1 and |goal - p| = hypot(1.7, 0.2) for p = (-0.6, 0.2).
  const double expected = 0.75 * 0.1 + 0.25 * std::hypot(1.7, 0.2);
  EXPECT_NEAR(Fitness({-0.6, 0.2}, {-0.5, 0.2}, kGoal, 0.75), expected, 1e-12);
  EXPECT_NEAR(Fitness({-0.6, 0.2}, {-0.5, 0.2}, kGoal, 1.0), 0.1, 1e-12);
  EXPECT_NEAR(Fitness({-0.6, 0.2}, {-0.5, 0.2}, kGoal, 0.0), std::hypot(1.7, 0.2), 1e-12);
}

// Defense: ball in the home half. By hand (k1 = 0.75):
//   robot 3 at (-0.6, 0.2):  0.75*0.1    + 0.25*1.71172 = 0.50293   min      -> active
//   robot 4 at (-0.2,-0.3):  0.75*0.58310+ 0.25*1.33417 = 0.77086   2nd min  -> passive
//   robot 2 at ( 0.3, 0.5):  0.75*0.85440+ 0.25*0.94340 = 0.87665   2nd max  -> supporter
//   robot 1 at (-0.9,-0.6):  0.75*0.89443+ 0.25*2.08806 = 1.19284   max      -> attacker
TEST(PrincipleRoles, DefenseTableFromScriptedPositions) {
  const Vec2 ball{-0.5, 0.2};
  const TeamView v = ScriptedView(
      ball, {Vec2{-1.0, 0.0}, {-0.9, -0.6}, {0.3, 0.5}, {-0.6, 0.2}, {-0.2, -0.3}},
      FarOpponents());
  EXPECT_NEAR(HandFitness(v.us[3].pos, ball, 0.75), 0.50293, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[4].pos, ball, 0.75), 0.77086, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[2].pos, ball, 0.75), 0.87665, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[1].pos, ball, 0.75), 1.19284, 1e-5);

  const Roles roles = AssignRoles(Tactic::kDefense, v, 0.75);
  EXPECT_EQ(roles[0], Role::kGoalkeeper);
  EXPECT_EQ(roles[3], Role::kActiveDefender);
  EXPECT_EQ(roles[4], Role::kPassiveDefender);
  EXPECT_EQ(roles[2], Role::kSupporter);
  EXPECT_EQ(roles[1], Role::kAttacker);

  // The strategy itself, on its first tick, reports the same.
  auto s = MakePrinciple();
  const TeamCommand cmd = DecideOn(*s, v);
  EXPECT_EQ(cmd.mode, static_cast<std::uint8_t>(Tactic::kDefense));
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    EXPECT_EQ(cmd.roles[r], static_cast<std::uint8_t>(roles[r])) << "robot " << r;
  }
}

// Attack: ball in the opponent half. By hand (k1 = 0.75):
//   robot 2 at (0.45,-0.15): 0.75*0.07071 + 0.25*0.66708 = 0.21980  min      -> attacker
//   robot 4 at (0.7,  0.4):  0.75*0.63246 + 0.25*0.56569 = 0.61576  2nd min  -> supporter
//   robot 1 at (0.1, -0.5):  0.75*0.5     + 0.25*1.11803 = 0.65451  2nd max  -> active
//   robot 3 at (-0.5, 0.0):  0.75*1.01980 + 0.25*1.6     = 1.16485  max      -> passive
TEST(PrincipleRoles, AttackTableFromScriptedPositions) {
  const Vec2 ball{0.5, -0.2};
  const TeamView v = ScriptedView(
      ball, {Vec2{-1.0, 0.0}, {0.1, -0.5}, {0.45, -0.15}, {-0.5, 0.0}, {0.7, 0.4}},
      {Vec2{1.0, 0.0}, {0.8, 0.6}, {-0.2, 0.7}, {0.0, -0.8}, {-0.6, 0.5}});
  EXPECT_NEAR(HandFitness(v.us[2].pos, ball, 0.75), 0.21980, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[4].pos, ball, 0.75), 0.61576, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[1].pos, ball, 0.75), 0.65451, 1e-5);
  EXPECT_NEAR(HandFitness(v.us[3].pos, ball, 0.75), 1.16485, 1e-5);

  const Roles roles = AssignRoles(Tactic::kAttack, v, 0.75);
  EXPECT_EQ(roles[0], Role::kGoalkeeper);
  EXPECT_EQ(roles[2], Role::kAttacker);
  EXPECT_EQ(roles[4], Role::kSupporter);
  EXPECT_EQ(roles[1], Role::kActiveDefender);
  EXPECT_EQ(roles[3], Role::kPassiveDefender);

  auto s = MakePrinciple();
  const TeamCommand cmd = DecideOn(*s, v);
  EXPECT_EQ(cmd.mode, static_cast<std::uint8_t>(Tactic::kAttack));
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    EXPECT_EQ(cmd.roles[r], static_cast<std::uint8_t>(roles[r])) << "robot " << r;
  }
}

// k1 = 1 ranks by the ball distance alone: robot 1 (0.5 from the ball) now beats
// robot 4 (0.63246), so they trade supporter and active defender.
TEST(PrincipleRoles, K1ChangesTheRanking) {
  const TeamView v = ScriptedView(
      {0.5, -0.2}, {Vec2{-1.0, 0.0}, {0.1, -0.5}, {0.45, -0.15}, {-0.5, 0.0}, {0.7, 0.4}},
      FarOpponents());
  auto s = MakePrinciple("principle(k1=1)");
  DecideOn(*s, v);
  EXPECT_EQ(s->roles()[2], Role::kAttacker);
  EXPECT_EQ(s->roles()[1], Role::kSupporter);
  EXPECT_EQ(s->roles()[4], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[3], Role::kPassiveDefender);
}

// Two players mirrored across the ball's line have exactly equal f: the lower index
// gets the lower rank.
TEST(PrincipleRoles, TiesGoToTheLowerIndex) {
  const TeamView v = ScriptedView(
      {-0.3, 0.0},
      {Vec2{-1.0, 0.0}, {-0.6, -0.6}, {-0.5, 0.3}, {-0.5, -0.3}, {-0.6, 0.6}},
      FarOpponents());
  ASSERT_EQ(Fitness(v.us[2].pos, v.ball.pos, kGoal, 0.75),
            Fitness(v.us[3].pos, v.ball.pos, kGoal, 0.75));
  ASSERT_EQ(Fitness(v.us[1].pos, v.ball.pos, kGoal, 0.75),
            Fitness(v.us[4].pos, v.ball.pos, kGoal, 0.75));
  const auto order = RankByFitness(v, 0.75);
  EXPECT_EQ(order, (std::array<int, 4>{2, 3, 1, 4}));
  const Roles roles = AssignRoles(Tactic::kDefense, v, 0.75);
  EXPECT_EQ(roles[2], Role::kActiveDefender);
  EXPECT_EQ(roles[3], Role::kPassiveDefender);
  EXPECT_EQ(roles[1], Role::kSupporter);
  EXPECT_EQ(roles[4], Role::kAttacker);
}

TEST(PrincipleTactic, SelectorHysteresis) {
  TacticSelector sel(0.0, 0.05);
  EXPECT_EQ(sel.Update(0.01), Tactic::kAttack);  // no current tactic: the ball's side
  for (double x : {-0.04, 0.04, -0.049, 0.0, -0.03}) {
    EXPECT_EQ(sel.Update(x), Tactic::kAttack) << x;
  }
  EXPECT_EQ(sel.Update(-0.051), Tactic::kDefense);
  for (double x : {0.04, -0.01, 0.049, 0.05})
    EXPECT_EQ(sel.Update(x), Tactic::kDefense) << x;
  EXPECT_EQ(sel.Update(0.051), Tactic::kAttack);
  sel.Reset();
  EXPECT_EQ(sel.Update(0.0), Tactic::kDefense);  // on the line counts as the home half
  EXPECT_THROW(TacticSelector(0.0, -0.1), std::invalid_argument);
}

TEST(PrincipleTactic, ConfigurableHalfwayLine) {
  TacticSelector sel(0.2, 0.0);
  EXPECT_EQ(sel.Update(0.1), Tactic::kDefense);
  EXPECT_EQ(sel.Update(0.21), Tactic::kAttack);
  auto s = MakePrinciple("principle(halfway_x=0.2)");
  TeamView v = test::MakeView();
  v.ball.pos = {0.1, 0.0};
  EXPECT_EQ(DecideOn(*s, v).mode, static_cast<std::uint8_t>(Tactic::kDefense));
}

// The ball hovering on the halfway line (+-4 cm, inside the 5 cm hysteresis) for three
// seconds: the tactic and the roles never change. Past the hysteresis they do, once.
TEST(PrincipleTactic, NoFlickerWhenTheBallHoversAtTheLine) {
  auto s = MakePrinciple();
  TeamView v = test::MakeView();
  v.ball.pos = {0.04, 0.1};
  const TeamCommand first = s->Decide(v);
  int mode_changes = 0, role_changes = 0;
  TeamCommand prev = first;
  for (int k = 1; k < 180; ++k) {
    v.tick = k;
    v.ball.pos.x = 0.04 * std::cos(0.3 * k);
    const TeamCommand cmd = s->Decide(v);
    mode_changes += cmd.mode != prev.mode;
    role_changes += cmd.roles != prev.roles;
    prev = cmd;
  }
  EXPECT_EQ(first.mode, static_cast<std::uint8_t>(Tactic::kAttack));
  EXPECT_EQ(mode_changes, 0);
  EXPECT_EQ(role_changes, 0);

  v.ball.pos.x = -0.06;
  v.tick = 180;
  const TeamCommand after = s->Decide(v);
  EXPECT_EQ(after.mode, static_cast<std::uint8_t>(Tactic::kDefense));
  // Re-assigned from the defense table at once: the min-f robot is the active defender.
  const auto order = RankByFitness(v, 0.75);
  EXPECT_EQ(s->roles()[order[0]], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[order[3]], Role::kAttacker);
}

// E8: in the attack tactic, once the supporter is nearer to the ball than the attacker
// by more than swap_margin, they swap; within the margin they do not, in either
// direction, so they do not swap back and forth.
TEST(PrincipleE8, SupporterOvertakesTheAttacker) {
  auto s = MakePrinciple("principle(swap_margin=0.05)");
  TeamView v = ScriptedView(
      {0.5, -0.2}, {Vec2{-1.0, 0.0}, {0.1, -0.5}, {0.45, -0.15}, {-0.5, 0.0}, {0.7, 0.4}},
      FarOpponents());
  DecideOn(*s, v);
  ASSERT_EQ(s->roles()[2], Role::kAttacker);
  ASSERT_EQ(s->roles()[4], Role::kSupporter);

  // The ball rolls towards the supporter: attacker at 0.35 m, supporter at 0.32 m
  // (nearer, but by less than the margin): no swap.
  v.tick = 1;
  v.ball.pos = {0.7, 0.08};
  ASSERT_NEAR(Distance(v.us[4].pos, v.ball.pos), 0.32, 1e-9);
  const double d_att = Distance(v.us[2].pos, v.ball.pos);
  ASSERT_GT(d_att, 0.32);
  ASSERT_LT(d_att, 0.32 + 0.05);
  s->Decide(v);
  EXPECT_EQ(s->roles()[2], Role::kAttacker);
  EXPECT_EQ(s->roles()[4], Role::kSupporter);

  // Clearly nearer: the supporter becomes the attacker and vice versa.
  v.tick = 2;
  v.ball.pos = {0.7, 0.25};
  ASSERT_LT(Distance(v.us[4].pos, v.ball.pos) + 0.05, Distance(v.us[2].pos, v.ball.pos));
  const TeamCommand cmd = s->Decide(v);
  EXPECT_EQ(s->roles()[4], Role::kAttacker);
  EXPECT_EQ(s->roles()[2], Role::kSupporter);
  EXPECT_EQ(cmd.roles[4], static_cast<std::uint8_t>(Role::kAttacker));
  EXPECT_EQ(s->ball_goer(), 4);
  // The defenders keep their roles.
  EXPECT_EQ(s->roles()[1], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[3], Role::kPassiveDefender);

  // A ball just on robot 2's side of the two: the new supporter is nearer, but by less
  // than the margin: no swap back.
  v.tick = 3;
  const Vec2 mid = (v.us[2].pos + v.us[4].pos) * 0.5;
  v.ball.pos = mid + (v.us[2].pos - v.us[4].pos).Normalized() * 0.01;
  const double d2 = Distance(v.us[2].pos, v.ball.pos);
  const double d4 = Distance(v.us[4].pos, v.ball.pos);
  ASSERT_LT(d2, d4);
  ASSERT_GT(d2 + 0.05, d4);
  s->Decide(v);
  EXPECT_EQ(s->roles()[4], Role::kAttacker);
  EXPECT_EQ(s->roles()[2], Role::kSupporter);
}

TEST(PrincipleE8, NoSwapInTheDefenseTactic) {
  auto s = MakePrinciple();
  TeamView v = ScriptedView(
      {-0.5, 0.2}, {Vec2{-1.0, 0.0}, {-0.9, -0.6}, {0.3, 0.5}, {-0.6, 0.2}, {-0.2, -0.3}},
      FarOpponents());
  DecideOn(*s, v);
  const Roles before = s->roles();
  // The supporter (robot 2) is now much nearer to the ball than the attacker (robot 1);
  // roles stay until the tactic changes.
  v.tick = 1;
  v.ball.pos = {-0.01, 0.45};  // still the home half
  ASSERT_LT(Distance(v.us[2].pos, v.ball.pos), Distance(v.us[1].pos, v.ball.pos) - 0.5);
  s->Decide(v);
  EXPECT_EQ(s->roles(), before);
}

TEST(PrincipleRoles, GiveRoleSwaps) {
  Roles roles{Role::kGoalkeeper, Role::kActiveDefender, Role::kPassiveDefender,
              Role::kSupporter, Role::kAttacker};
  GiveRole(roles, 2, Role::kAttacker);
  EXPECT_EQ(roles[2], Role::kAttacker);
  EXPECT_EQ(roles[4], Role::kPassiveDefender);
  GiveRole(roles, 0, Role::kAttacker);  // the goalkeeper never changes
  EXPECT_EQ(roles[0], Role::kGoalkeeper);
  EXPECT_EQ(RobotWithRole(roles, Role::kAttacker), 2);
}

}  // namespace
}  // namespace pitchlab
