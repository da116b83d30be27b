// CountAreas / RobotInArea: "in an area" = over half of the robot's square inside.
#include "engine/tick_facts.h"

#include <gtest/gtest.h>

#include "tests/engine/referee/referee_test_util.h"

namespace pitchlab {
namespace {

using testing::Scene;

constexpr double kSize = 0.075;

TEST(RobotInAreaTest, OverHalfInsideCounts) {
  const Rect area{0.0, 0.0, 1.0, 1.0};
  EXPECT_TRUE(RobotInArea(area, {0.5, 0.5}, kSize));
  // Centre a millimetre either side of the edge.
  EXPECT_TRUE(RobotInArea(area, {0.001, 0.5}, kSize));
  EXPECT_FALSE(RobotInArea(area, {-0.001, 0.5}, kSize));
  // Exactly half inside, in exact binary arithmetic (a 1/16 m square): not "in".
  EXPECT_FALSE(RobotInArea(area, {0.0, 0.5}, 0.0625));
  EXPECT_TRUE(RobotInArea(area, {0.0078125, 0.5}, 0.0625));
  // Near a corner: a quarter of the square inside at most.
  EXPECT_FALSE(RobotInArea(area, {0.0, 0.0}, kSize));
  EXPECT_FALSE(RobotInArea(area, {2.0, 2.0}, kSize));
}

TEST(CountAreasTest, FirstHalfHomeDefendsNegativeX) {
  Scene s(0);
  const double hl = s.config.field.HalfLength();
  // Home robots 0 and 1 in the goal area at x = -hl + 0.05, robot 2 in the penalty
  // area outside the goal area; away robot 3 in the home goal area.
  s.world.robots[kHome][0].pos = {-hl + 0.05, 0.0};
  s.world.robots[kHome][1].pos = {-hl + 0.05, 0.15};
  s.world.robots[kHome][2].pos = {-hl + 0.30, 0.0};
  s.world.robots[kAway][3].pos = {-hl + 0.10, -0.1};
  const TickFacts facts = s.Facts();
  const AreaCounts home = CountAreas(facts, kHome);
  EXPECT_EQ(home.own_goal_area, 2);
  EXPECT_EQ(home.own_goal_area_mask, 0b11);
  EXPECT_EQ(home.own_penalty_area, 3);
  EXPECT_EQ(home.opponent_goal_area, 0);
  const AreaCounts away = CountAreas(facts, kAway);
  EXPECT_EQ(away.own_goal_area, 0);
  EXPECT_EQ(away.own_penalty_area, 0);
  EXPECT_EQ(away.opponent_goal_area, 1);
}

TEST(CountAreasTest, SecondHalfSidesSwap) {
  Scene s(1);
  const double hl = s.config.field.HalfLength();
  s.world.robots[kHome][4].pos = {hl - 0.05, 0.0};  // home now defends +x
  s.world.robots[kAway][2].pos = {hl - 0.05, 0.2};  // away attacks +x
  s.world.robots[kAway][3].pos = {-hl + 0.2, 0.0};  // in away's own penalty area
  const TickFacts facts = s.Facts();
  const AreaCounts home = CountAreas(facts, kHome);
  EXPECT_EQ(home.own_goal_area, 1);
  EXPECT_EQ(home.own_goal_area_mask, 1u << 4);
  EXPECT_EQ(home.own_penalty_area, 1);
  const AreaCounts away = CountAreas(facts, kAway);
  EXPECT_EQ(away.opponent_goal_area, 1);
  EXPECT_EQ(away.own_penalty_area, 1);
  EXPECT_EQ(away.own_goal_area, 0);
}

TEST(CountAreasTest, CountsFilledOnceForTheTickAreTheCountsOnDemand) {
  for (int half : {0, 1}) {
    Scene s(half);
    const double hl = s.config.field.HalfLength();
    s.world.robots[kHome][0].pos = {-hl + 0.05, 0.0};
    s.world.robots[kHome][1].pos = {hl - 0.05, 0.1};
    s.world.robots[kAway][2].pos = {-hl + 0.25, -0.1};
    s.world.robots[kAway][0].pos = {hl - 0.04, 0.0};
    TickFacts facts = s.Facts();
    ASSERT_FALSE(facts.areas.has_value());
    const std::array<AreaCounts, kTeams> all = CountAllAreas(facts);
    for (int t : {kHome, kAway}) {
      const AreaCounts now = CountAreas(facts, t);
      EXPECT_EQ(all[t].own_goal_area, now.own_goal_area);
      EXPECT_EQ(all[t].own_goal_area_mask, now.own_goal_area_mask);
      EXPECT_EQ(all[t].own_penalty_area, now.own_penalty_area);
      EXPECT_EQ(all[t].opponent_goal_area, now.opponent_goal_area);
    }
    // Filled counts are what the rules read (Match::Step fills them once per tick).
    facts.areas = all;
    (*facts.areas)[kHome].own_penalty_area = 5;
    EXPECT_EQ(CountAreas(facts, kHome).own_penalty_area, 5);
  }
}

TEST(CountAreasTest, QuietSceneIsEmpty) {
  for (int half : {0, 1}) {
    Scene s(half);
    for (int t : {kHome, kAway}) {
      const AreaCounts c = CountAreas(s.Facts(), t);
      EXPECT_EQ(c.own_goal_area + c.own_penalty_area + c.opponent_goal_area, 0);
    }
  }
}

}  // namespace
}  // namespace pitchlab
