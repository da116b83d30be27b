// MatchStats mode and role shares (engine/match_stats.h) on scripted sequences of
// TickFacts. Expected values are derived from the definitions in the header comment.
#include <gtest/gtest.h>

#include <array>

#include "tests/engine/match_stats_test_util.h"

namespace pitchlab {
namespace {

using testing::Script;

TEST(MatchStatsLabels, ModeAndRoleSharesByName) {
  std::array<LabelSet, kTeams> labels;
  labels[kHome].modes = {"defense", "attack"};
  labels[kHome].roles = {"goalkeeper", "attacker", "supporter", "defender"};
  Script s({}, labels);
  for (int i = 0; i < 10; ++i) {
    TeamCommand& home = s.commands[kHome];
    home.mode = i < 4 ? 0 : (i < 9 ? 1 : kNoLabel);  // 4 defense, 5 attack, 1 none
    // Robot 4 reports an undeclared role index on the last 2 ticks.
    home.roles = {0, 1, 2, 2, static_cast<std::uint8_t>(i < 8 ? kNoLabel : 7)};
    s.Tick();
  }
  const MatchStats m = s.Result();
  const auto& mode = m.team[kHome].mode_share;
  ASSERT_EQ(mode.size(), 3u);
  EXPECT_DOUBLE_EQ(mode.at("defense"), 0.4);
  EXPECT_DOUBLE_EQ(mode.at("attack"), 0.5);
  EXPECT_DOUBLE_EQ(mode.at(""), 0.1);
  const auto& role = m.team[kHome].role_share;  // over 50 robot-ticks
  ASSERT_EQ(role.size(), 6u);
  EXPECT_DOUBLE_EQ(role.at("goalkeeper"), 10.0 / 50.0);
  EXPECT_DOUBLE_EQ(role.at("attacker"), 10.0 / 50.0);
  EXPECT_DOUBLE_EQ(role.at("supporter"), 20.0 / 50.0);
  EXPECT_DOUBLE_EQ(role.at("defender"), 0.0);  // declared, never reported
  EXPECT_DOUBLE_EQ(role.at(""), 8.0 / 50.0);
  EXPECT_DOUBLE_EQ(role.at("#7"), 2.0 / 50.0);
  // Away reports no labels at all: everything is unlabelled.
  const TeamStats& away = m.team[kAway];
  ASSERT_EQ(away.mode_share.size(), 1u);
  EXPECT_DOUBLE_EQ(away.mode_share.at(""), 1.0);
  ASSERT_EQ(away.role_share.size(), 1u);
  EXPECT_DOUBLE_EQ(away.role_share.at(""), 1.0);
}

}  // namespace
}  // namespace pitchlab
