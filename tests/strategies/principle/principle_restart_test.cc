// principle: restarts (the designated robot plays the ball; the opponents' restarts are
// respected), role re-assignment at restarts, labels, parameters and determinism.
#include <gtest/gtest.h>

#include "strategies/core/registry.h"
#include "strategies/principle/principle.h"
#include "tests/strategies/principle/principle_views.h"

namespace pitchlab {
namespace {

using test::FarOpponents;
using test::MakePrinciple;
using test::ScriptedView;

// The kick-off placement of the engine (engine/referee/restart_placement.cc), in the
// kicking team's frame: robot 1 right behind the ball.
TeamView KickOffView(RestartOwner owner) {
  TeamView v = ScriptedView(
      {0.0, 0.0},
      {Vec2{-1.025, 0.0}, {-0.07, 0.0}, {-0.37, 0.45}, {-0.37, -0.45}, {-0.57, 0.0}},
      {Vec2{1.025, 0.0}, {0.37, 0.0}, {0.37, 0.45}, {0.37, -0.45}, {0.57, 0.0}});
  v.game_state = GameState::kPlaceKick;
  v.restart_owner = owner;
  return v;
}

TEST(PrincipleRestart, OurKickOffTheRobotBehindTheBallPlaysIt) {
  auto s = MakePrinciple();
  TeamView v = KickOffView(RestartOwner::kUs);
  s->Decide(v);
  EXPECT_EQ(s->restart_robot(), 1);
  EXPECT_EQ(s->ball_goer(), 1);
  EXPECT_EQ(s->tactic(), Tactic::kDefense);  // the ball on the line: home half
  EXPECT_EQ(s->roles()[1], Role::kActiveDefender);
  EXPECT_TRUE(s->plan()[1].goes_for_ball);
  // Played forward (the ball stays put in this model) it reaches the ball; nobody else
  // goes near it.
  double closest = 1e9, others = 1e9;
  for (int k = 0; k < 90; ++k) {
    v = test::PlayForward(*s, v, 1);
    closest = std::min(closest, Distance(v.us[1].pos, v.ball.pos));
    for (int r = 2; r < kRobotsPerTeam; ++r) {
      others = std::min(others, Distance(v.us[r].pos, v.ball.pos));
    }
  }
  EXPECT_LT(closest, 0.5 * v.robot_size + v.ball_radius + 0.005);
  EXPECT_GT(others, DefaultPrincipleParams().possession_distance);
}

TEST(PrincipleRestart, TheirKickOffFieldRobotsStayPut) {
  auto s = MakePrinciple();
  const TeamCommand cmd = s->Decide(KickOffView(RestartOwner::kThem));
  EXPECT_EQ(s->restart_robot(), -1);
  EXPECT_EQ(s->ball_goer(), -1);
  for (int r = 1; r < kRobotsPerTeam; ++r) {
    EXPECT_EQ(cmd.wheels[r].left, 0.0) << r;
    EXPECT_EQ(cmd.wheels[r].right, 0.0) << r;
  }
  // Labels are reported all the same.
  for (int r = 0; r < kRobotsPerTeam; ++r) EXPECT_NE(cmd.roles[r], kNoLabel);
  EXPECT_NE(cmd.mode, kNoLabel);
}

TEST(PrincipleRestart, FreeBallTheNearestFieldRobotGoes) {
  auto s = MakePrinciple();
  // Free-ball spot of our attacking left quarter; robot 3 is the nearest of ours.
  TeamView v = ScriptedView(
      {0.55, 0.6},
      {Vec2{-1.0, 0.0}, {-0.2, 0.3}, {-0.2, -0.3}, {0.30, 0.6}, {-0.5, -0.6}},
      {Vec2{1.0, 0.0}, {0.8, 0.6}, {0.3, -0.3}, {0.3, -0.6}, {0.6, -0.5}});
  v.game_state = GameState::kFreeBall;
  v.restart_owner = RestartOwner::kAnyone;
  s->Decide(v);
  EXPECT_EQ(s->tactic(), Tactic::kAttack);
  EXPECT_EQ(s->restart_robot(), 3);
  EXPECT_EQ(s->roles()[3], Role::kAttacker);
  EXPECT_EQ(s->ball_goer(), 3);
  // It stays the designated robot through the restart, even if another gets nearer.
  v.tick = 1;
  v.us[1].pos = {0.5, 0.55};
  s->Decide(v);
  EXPECT_EQ(s->ball_goer(), 3);
  EXPECT_EQ(s->roles()[3], Role::kAttacker);
  // Back in play (robot 1 back where it was) the roles are kept: no tactic change.
  v.tick = 2;
  v.us[1].pos = {-0.2, 0.3};
  v.game_state = GameState::kPlay;
  v.restart_owner = RestartOwner::kAnyone;
  s->Decide(v);
  EXPECT_EQ(s->restart_robot(), -1);
  EXPECT_EQ(s->roles()[3], Role::kAttacker);
}

TEST(PrincipleRestart, OurGoalKickTheGoalkeeperPlaysIt) {
  auto s = MakePrinciple();
  TeamView v = ScriptedView(
      {-1.02, 0.0},
      {Vec2{-1.0625, 0.0},
       {-0.65, 0.675},
       {-0.65, 0.225},
       {-0.65, -0.225},
       {-0.65, -0.675}},
      {Vec2{1.0, 0.0}, {0.15, 0.5}, {0.15, 0.2}, {0.15, -0.2}, {0.15, -0.5}});
  v.game_state = GameState::kGoalKick;
  v.restart_owner = RestartOwner::kUs;
  s->Decide(v);
  EXPECT_EQ(s->restart_robot(), 0);
  EXPECT_EQ(s->ball_goer(), 0);
  EXPECT_TRUE(s->plan()[0].goes_for_ball);
}

TEST(PrincipleRestart, RolesAreReassignedAtARestart) {
  auto s = MakePrinciple();
  TeamView v = ScriptedView(
      {-0.5, 0.2}, {Vec2{-1.0, 0.0}, {-0.9, -0.6}, {0.3, 0.5}, {-0.6, 0.2}, {-0.2, -0.3}},
      FarOpponents());
  s->Decide(v);
  ASSERT_EQ(s->roles()[3], Role::kActiveDefender);
  // In play, robots move without a tactic change: roles stay.
  v.tick = 1;
  std::swap(v.us[1].pos, v.us[3].pos);
  s->Decide(v);
  EXPECT_EQ(s->roles()[3], Role::kActiveDefender);
  // A restart (their free kick) re-assigns from the fitness, same tactic.
  v.tick = 2;
  v.game_state = GameState::kFreeKick;
  v.restart_owner = RestartOwner::kThem;
  s->Decide(v);
  EXPECT_EQ(s->roles()[1], Role::kActiveDefender);
  EXPECT_EQ(s->roles()[3], Role::kAttacker);
}

TEST(PrincipleStrategy, LabelsAndRegistration) {
  auto s = MakePrinciple();
  const LabelSet labels = s->Labels();
  EXPECT_EQ(labels.modes, (std::vector<std::string>{"defense", "attack"}));
  EXPECT_EQ(labels.roles,
            (std::vector<std::string>{"goalkeeper", "active_defender", "passive_defender",
                                      "supporter", "attacker"}));
  ASSERT_NE(FindStrategy("principle"), nullptr);
  EXPECT_THROW(MakeStrategy("principle(k1=1.5)"), std::invalid_argument);
  EXPECT_THROW(MakeStrategy("principle(k2=0.25)"), std::invalid_argument);
  EXPECT_NO_THROW(MakeStrategy("principle(k1=0,possession_distance=0.12)"));
}

TEST(PrincipleStrategy, EveryQuantityIsADeclaredParameter) {
  const ParamTable& table = PrincipleParamTable();
  const ParamSpec* k1 = table.Find("k1");
  ASSERT_NE(k1, nullptr);
  EXPECT_EQ(std::get<double>(k1->default_value), 0.75);
  EXPECT_EQ(k1->min, 0.0);
  EXPECT_EQ(k1->max, 1.0);
  EXPECT_TRUE(k1->tunable);
  EXPECT_EQ(table.Find("k2"), nullptr);  // derived, not a parameter
  for (const char* name :
       {"halfway_x", "tactic_hysteresis", "possession_distance", "swap_margin",
        "keeper_line", "keeper_reach", "passive_standoff", "attacker_wait_x",
        "supporter_wait_y", "active_defense_line", "passive_defense_line",
        "supporter_line_y", "area_margin", "ball_standoff", "max_speed", "kick_speed"}) {
    const ParamSpec* spec = table.Find(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_FALSE(spec->help.empty()) << name;
    if (spec->type == ParamType::kDouble) {
      EXPECT_FALSE(spec->unit.empty()) << name;
    }
  }
  for (const ParamSpec& spec : table) EXPECT_FALSE(spec.help.empty()) << spec.name;
  // The values a spec gives reach the strategy.
  auto s = MakePrinciple("principle(k1=0.6,possession_distance=0.12,keeper_reach=0.1)");
  EXPECT_EQ(s->principle_params().k1, 0.6);
  EXPECT_EQ(s->principle_params().possession_distance, 0.12);
  EXPECT_EQ(s->principle_params().keeper_reach, 0.1);
  EXPECT_DOUBLE_EQ(s->principle_params().k2(), 0.4);
}

TEST(PrincipleStrategy, DeterministicAfterReset) {
  auto s = MakePrinciple();
  const auto views = test::SyntheticViews(7, 600);
  std::vector<TeamCommand> first;
  for (const TeamView& v : views) first.push_back(s->Decide(v));
  s->Reset(7);
  for (std::size_t k = 0; k < views.size(); ++k) {
    const TeamCommand cmd = s->Decide(views[k]);
    ASSERT_EQ(cmd.mode, first[k].mode) << k;
    ASSERT_EQ(cmd.roles, first[k].roles) << k;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      ASSERT_EQ(cmd.wheels[r].left, first[k].wheels[r].left) << k;
      ASSERT_EQ(cmd.wheels[r].right, first[k].wheels[r].right) << k;
      ASSERT_TRUE(std::isfinite(cmd.wheels[r].left));
      ASSERT_LE(std::abs(cmd.wheels[r].left), views[k].max_wheel_speed);
    }
  }
}

}  // namespace
}  // namespace pitchlab
