// The team kit (counter, zone, assign): the principle parameters it exposes are
// declared by principle's own table, and read back into the fields they name.
#include "strategies/teams/team_kit.h"

#include <gtest/gtest.h>

#include <string>

#include "strategies/core/params.h"
#include "strategies/principle/principle_params.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

const char* const kKitNames[] = {
    "possession_distance", "shot_margin",         "keeper_line", "keeper_reach",
    "keeper_clear_angle",  "defender_clear_cone", "area_margin", "ball_standoff",
    "keeper_keep_off",     "wall_guard",
};

TEST(TeamKitTest, DeclaresPrinciplesSpecsUnchanged) {
  const ParamTable kit = TeamKitTable(SkillParams{});
  const ParamTable& principle = PrincipleParamTable();
  std::size_t i = 0;
  for (const char* name : kKitNames) {
    SCOPED_TRACE(name);
    ASSERT_LT(i, kit.size());
    const ParamSpec& k = kit.specs()[i++];  // in the kit's order
    const ParamSpec* p = principle.Find(name);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(k.name, p->name);
    EXPECT_EQ(k.type, p->type);
    EXPECT_EQ(k.default_value, p->default_value);
    EXPECT_EQ(k.min, p->min);
    EXPECT_EQ(k.max, p->max);
    EXPECT_EQ(k.unit, p->unit);
    EXPECT_EQ(k.help, p->help);
    EXPECT_EQ(k.tunable, p->tunable);
    EXPECT_EQ(k.scale, p->scale);
  }
  ASSERT_LT(i, kit.size());
  EXPECT_EQ(kit.specs()[i].name, "restart_follow_up");
}

TEST(TeamKitTest, ReadsValuesIntoPrincipleFields) {
  ParamValues v = TeamKitTable(SkillParams{}).Defaults("counter");
  const PrincipleParams defaults = ReadTeamKit(v);
  const PrincipleParams principle = DefaultPrincipleParams();
  EXPECT_EQ(defaults.keeper_clear_angle, principle.keeper_clear_angle);
  EXPECT_EQ(defaults.k1, principle.k1);  // not exposed: principle's default

  v.Set("keeper_clear_angle", 0.5);
  v.Set("wall_guard", false);
  v.Set("ball_standoff", 0.3);
  const PrincipleParams p = ReadTeamKit(v);
  EXPECT_EQ(p.keeper_clear_angle, 0.5);
  EXPECT_FALSE(p.wall_guard);
  EXPECT_EQ(p.ball_standoff, 0.3);
  EXPECT_EQ(p.keeper_keep_off, principle.keeper_keep_off);
}

}  // namespace
}  // namespace pitchlab
