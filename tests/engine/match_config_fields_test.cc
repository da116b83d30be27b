// The match-condition table (engine/match_config_fields.h): every MatchConfig field has
// exactly one entry, and validation, JSON both ways and KEY=VALUE parsing follow it.
#include "engine/match_config_fields.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>

#include "engine/match_config_json.h"

namespace pitchlab {
namespace {

// Counts an aggregate's members: the most initializers `T{...}` accepts (each member,
// nested structs included, is initialised from one AnyMember).
struct AnyMember {
  template <typename T>
  operator T() const;  // never defined: only used in unevaluated requires-expressions
};

template <typename T, typename... Members>
constexpr std::size_t MemberCount() {
  if constexpr (requires { T{Members{}..., AnyMember{}}; }) {
    return MemberCount<T, Members..., AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

std::size_t EntriesInGroup(std::string_view group) {
  std::size_t n = 0;
  for (const MatchField& f : MatchFields()) n += f.group() == group ? 1 : 0;
  return n;
}

// Where an entry's member lives in `c`, and how big it is.
std::pair<const char*, std::size_t> Member(MatchConfig& c, const MatchField& f) {
  switch (f.type) {
    case MatchFieldType::kNumber:
      return {reinterpret_cast<const char*>(&f.number(c)), sizeof(double)};
    case MatchFieldType::kInteger:
      return {reinterpret_cast<const char*>(&f.integer(c)), sizeof(int)};
    case MatchFieldType::kPreset:
      return {reinterpret_cast<const char*>(&f.preset_member(c)), sizeof(std::string)};
    case MatchFieldType::kChoice:  // an enum of one byte (stats_config.h, body_params.h)
      return {static_cast<const char*>(f.choice_member(c)), 1};
  }
  return {nullptr, 0};
}

template <typename S>
bool Inside(const std::pair<const char*, std::size_t>& m, const S& s) {
  const char* begin = reinterpret_cast<const char*>(&s);
  return m.first >= begin && m.first + m.second <= begin + sizeof(S);
}

TEST(MatchConfigFields, EveryMemberHasExactlyOneEntry) {
  // As many entries in each group as its struct has members...
  EXPECT_EQ(EntriesInGroup("field"), MemberCount<FieldGeometry>());
  EXPECT_EQ(EntriesInGroup("robot"), MemberCount<RobotParams>());
  EXPECT_EQ(EntriesInGroup("ball"), MemberCount<BallParams>());
  EXPECT_EQ(EntriesInGroup("referee"), MemberCount<RefereeConfig>());
  EXPECT_EQ(EntriesInGroup("camera"), MemberCount<CameraConfig>());
  EXPECT_EQ(EntriesInGroup("stats"), MemberCount<StatsConfig>());
  EXPECT_EQ(EntriesInGroup(""), MemberCount<MatchConfig>() - 6);  // minus the 6 groups
  // ...each naming a different member, inside its group's struct, by a unique key.
  MatchConfig c;
  std::set<const char*> members;
  std::set<std::string> keys;
  for (const MatchField& f : MatchFields()) {
    const auto m = Member(c, f);
    EXPECT_TRUE(members.insert(m.first).second) << f.key << " shares a member";
    EXPECT_TRUE(keys.insert(f.key).second) << f.key << " declared twice";
    const std::string_view g = f.group();
    const bool inside = g == "field"     ? Inside(m, c.field)
                        : g == "robot"   ? Inside(m, c.robot)
                        : g == "ball"    ? Inside(m, c.ball)
                        : g == "referee" ? Inside(m, c.referee)
                        : g == "camera"  ? Inside(m, c.camera)
                        : g == "stats"   ? Inside(m, c.stats)
                                         : Inside(m, c);
    EXPECT_TRUE(inside) << f.key;
    EXPECT_FALSE(f.help.empty()) << f.key;
  }
}

TEST(MatchConfigFields, DefaultsAreInTheirRangesAndValid) {
  for (const char* preset : {"mirosot", "vsss"}) {
    MatchConfig c;
    c.field = FieldPreset(preset);
    EXPECT_NO_THROW(ValidateMatchConfig(c)) << preset;
  }
}

// Every entry moved off its default, within its range, keeping the field consistent
// (lengths shrink by 3%, zeros move up by 1% of the range, integers by one).
MatchConfig EveryFieldChanged() {
  MatchConfig c;
  SetMatchField(c, "field", "vsss");
  c.field.name = "vsss";
  SetMatchField(c, "physics", "firasim");
  for (const MatchField& f : MatchFields()) {
    if (f.type == MatchFieldType::kChoice) {  // the next name after the default's
      SetMatchField(c, f, f.choices.at(1));
      continue;
    }
    if (!f.IsNumber()) continue;
    const double d = std::get<double>(GetMatchField(c, f));
    double v = d == 0.0 ? f.min + 0.01 * (f.max - f.min) : d * 0.97;
    if (f.type == MatchFieldType::kInteger) v = f.InRange(d + 1) ? d + 1 : d - 1;
    SetMatchField(c, f, v);
  }
  return c;
}

TEST(MatchConfigFields, JsonRoundTripsAConfigWithEveryFieldChanged) {
  const MatchConfig c = EveryFieldChanged();
  ASSERT_NO_THROW(ValidateMatchConfig(c));
  const MatchConfig defaults;
  for (const MatchField& f : MatchFields()) {
    EXPECT_NE(GetMatchField(c, f), GetMatchField(defaults, f)) << f.key;
  }
  const MatchConfig back = MatchConfigFromJson(MatchConfigJson(c));
  EXPECT_TRUE(back == c) << MatchConfigJson(back) << "\n" << MatchConfigJson(c);
  EXPECT_EQ(MatchConfigJson(back), MatchConfigJson(c));
  EXPECT_TRUE(MatchConfigFromJson(MatchConfigJson(defaults)) == defaults);
}

// The layout of the JSON is the one replays and result files always had, plus the keys
// that were missing (field.wall_thickness) and the stats group (how statistics are
// measured, with the definitions by name).
TEST(MatchConfigFields, JsonKeepsItsLayout) {
  EXPECT_EQ(
      MatchConfigJson(MatchConfig{}),
      R"({"field":{"name":"mirosot","length":2.2,"width":1.8,"wall_thickness":0.025,)"
      R"("corner_triangle":0.07,"goal_width":0.4,"goal_depth":0.15,)"
      R"("goal_area_width":0.5,)"
      R"("goal_area_depth":0.15,"penalty_area_width":0.8,"penalty_area_depth":0.35,)"
      R"("penalty_spot_distance":0.375,"free_ball_spot_from_goal_line":0.55,)"
      R"("free_ball_spot_from_side_wall":0.3,"centre_circle_radius":0.25},)"
      R"("robot":{"size":0.075,"mass":0.45,"wheel_track":0.083,"max_wheel_speed":2.9,)"
      R"("linear_tau":0.2833333333333333,"angular_tau":0.06666666666666667,)"
      R"("traction":2.0,"turn_traction":2.0,"lateral_grip":1.0,"friction":0.3,)"
      R"("restitution":0.0},"ball":{"radius":0.02135,"mass":0.046,)"
      R"("rolling_deceleration":0.9,"restitution":0.6,"friction":0.1},)"
      R"("referee":{"area_persistence_ticks":20,"stalemate_ball_step":0.005,)"
      R"("stalemate_time":10.0,"wall_pin_distance":0.08,"wall_pin_ticks":50,)"
      R"("goalkeeper_charge_ticks":10,"charge_ball_distance":0.08,)"
      R"("charge_squeeze_ticks":5,"charge_knock_speed":0.3,)"
      R"("goalkeeper_hold_time":10.0,)"
      R"("goalkeeper_hold_distance":0.08,"disallowed_goal_window":1.0,)"
      R"("restart_state_time":1.0},"camera":{"position_noise":0.0,"heading_noise":0.0,)"
      R"("latency_ticks":0},"stats":{"control_distance":0.1,"min_pass_distance":0.3,)"
      R"("shot_confirm_distance":0.1,"pin_distance":0.1,"possession":"control",)"
      R"("passes":"control","stalemates":"pinning"},"decision_hz":60.0,"substeps":1,)"
      R"("max_closing_per_substep":0.008,"max_robot_closing_per_substep":0.016,)"
      R"("max_substeps":16,"velocity_iterations":8,)"
      R"("position_iterations":3,"half_duration":300.0,"placement_jitter":0.005,)"
      R"("placement_heading_jitter":0.05})");
}

TEST(MatchConfigFields, FromJsonFillsMissingKeysFromThePreset) {
  const MatchConfig vsss = MatchConfigFromJson(R"({"field":{"name":"vsss"}})");
  EXPECT_TRUE(vsss.field == FieldPreset("vsss"));
  // Explicit field keys override the preset whatever their order.
  const MatchConfig narrow =
      MatchConfigFromJson(R"({"field":{"goal_width":0.3,"name":"vsss"}})");
  EXPECT_EQ(narrow.field.goal_width, 0.3);
  EXPECT_EQ(narrow.field.length, FieldPreset("vsss").length);
  EXPECT_TRUE(MatchConfigFromJson("{}") == MatchConfig{});
}

// "message contains every one of `parts`"
::testing::AssertionResult Throws(const std::function<void()>& f,
                                  const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const std::string& p : parts) {
      if (m.find(p) == std::string::npos) {
        return ::testing::AssertionFailure() << "'" << m << "' lacks '" << p << "'";
      }
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no std::invalid_argument";
}

TEST(MatchConfigFields, FromJsonRefusesUnknownKeysAndWrongTypes) {
  EXPECT_TRUE(Throws([] { MatchConfigFromJson(R"({"camera":{"positon_noise":0.1}})"); },
                     {"camera.positon_noise", "did you mean 'camera.position_noise'"}));
  EXPECT_TRUE(Throws([] { MatchConfigFromJson(R"({"substeps":1.5})"); },
                     {"substeps", "an integer in [1, 64]"}));
  EXPECT_TRUE(Throws([] { MatchConfigFromJson(R"({"field":{"name":3}})"); },
                     {"'field.name'", "mirosot, vsss"}));
  EXPECT_TRUE(Throws([] { MatchConfigFromJson("not json"); }, {"not valid JSON"}));
  EXPECT_TRUE(Throws([] { MatchConfigFromJson(R"({"half_duration":-1})"); },
                     {"half_duration", "(0, 3600] (s)"}));
}

// Just outside each bound: the bound itself when it is open.
std::vector<double> Outside(const MatchField& f) {
  const double step = f.type == MatchFieldType::kInteger ? 1.0 : 0.01 * (f.max - f.min);
  return {f.min_open ? f.min : f.min - step, f.max_open ? f.max : f.max + step};
}

TEST(MatchConfigFields, ValidateRejectsEveryOutOfRangeValueNamingKeyAndRange) {
  for (const MatchField& f : MatchFields()) {
    if (!f.IsNumber()) continue;
    for (double v : Outside(f)) {
      MatchConfig c;
      if (f.type == MatchFieldType::kInteger) {
        f.integer(c) = static_cast<int>(v);
      } else {
        f.number(c) = v;
      }
      const std::string unit = f.unit.empty() ? "" : " (" + f.unit + ")";
      EXPECT_TRUE(Throws([&] { ValidateMatchConfig(c); }, {f.key, f.Range() + unit}))
          << f.key << " = " << v;
    }
  }
}

TEST(MatchConfigFields, ValidateChecksTheFieldFitsTogether) {
  MatchConfig c;
  c.field.goal_width = 1.9;
  EXPECT_TRUE(
      Throws([&] { ValidateMatchConfig(c); }, {"field.goal_width", "field.width"}));
  c = MatchConfig{};
  c.field.penalty_area_depth = 1.2;
  EXPECT_TRUE(Throws([&] { ValidateMatchConfig(c); }, {"field.penalty_area_depth"}));
  c = MatchConfig{};
  c.half_duration = 0.001;
  EXPECT_TRUE(Throws([&] { ValidateMatchConfig(c); }, {"half_duration * decision_hz"}));
}

TEST(MatchConfigFields, SetMatchFieldParsesAndExplainsErrors) {
  MatchConfig c;
  SetMatchField(c, "camera.position_noise", "0.002");
  EXPECT_EQ(c.camera.position_noise, 0.002);
  SetMatchField(c, "camera.latency_ticks", "+3");
  EXPECT_EQ(c.camera.latency_ticks, 3);
  SetMatchField(c, "field.name", "vsss");
  EXPECT_TRUE(c.field == FieldPreset("vsss"));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "camera.positon_noise", "1"); },
                     {"unknown match condition 'camera.positon_noise'",
                      "camera.heading_noise", "did you mean 'camera.position_noise'"}));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "fild", "vsss"); },
                     {"allowed: field, field.*, robot.*", "did you mean 'field'"}));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "camera.position_noise", "abc"); },
                     {"'camera.position_noise'", "'abc' (not a number)"}));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "camera.position_noise", "0.5"); },
                     {"must be a number in [0, 0.1] (m), got 0.5"}));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "camera.latency_ticks", "1.5"); },
                     {"an integer in [0, 60] (ticks)", "not an integer"}));
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "field", "vss"); },
                     {"one of mirosot, vsss", "did you mean 'vsss'"}));
}

TEST(MatchConfigFields, SettingsApplyThePresetFirst) {
  MatchConfig c;
  ApplyMatchSettings(c, {ParseMatchAssignment("field.goal_width=0.3"),
                         ParseMatchAssignment("field = vsss")});
  EXPECT_EQ(c.field.name, "vsss");
  EXPECT_EQ(c.field.goal_width, 0.3);
  EXPECT_EQ(c.field.length, FieldPreset("vsss").length);
  EXPECT_TRUE(
      Throws([] { ParseMatchAssignment("camera.position_noise"); }, {"KEY=VALUE"}));
  EXPECT_TRUE(Throws([] { ParseMatchAssignment("substeps=0"); }, {"[1, 64]"}));
}

// The physics preset sets robot.* and ball.*; explicit keys override it whatever their
// order; the keys that came with it are left out of the JSON only while they and the
// preset are at their defaults, so every config round-trips.
TEST(MatchConfigFields, PhysicsPresetSetsTheBodiesAndExplicitKeysOverrideIt) {
  MatchConfig c;
  ApplyMatchSettings(
      c, {ParseMatchAssignment("robot.mass=3"), ParseMatchAssignment("physics=firasim")});
  EXPECT_EQ(c.physics, "firasim");
  EXPECT_EQ(c.robot.mass, 3.0);  // explicit, though given before the preset
  EXPECT_EQ(c.robot.drive, DriveModel::kTorqueLimited);
  EXPECT_EQ(c.ball.restitution, PhysicsPreset("firasim").ball.restitution);
  EXPECT_TRUE(c.field == MatchConfig{}.field);  // the field is not the preset's
  EXPECT_TRUE(Throws([&] { SetMatchField(c, "physics", "firasm"); },
                     {"one of simurosot_2005, firasim, got 'firasm'"}));

  const std::string defaults = MatchConfigJson(MatchConfig{});
  for (const char* later : {"physics", "drive", "wheel_force", "inertia",
                            "robot_restitution", "stop_speed", "slide_friction"}) {
    EXPECT_EQ(defaults.find(std::string("\"") + later + "\""), std::string::npos)
        << later << " in " << defaults;
  }
  const std::string firasim = MatchConfigJson(c);
  EXPECT_NE(firasim.find("\"physics\":\"firasim\""), std::string::npos) << firasim;
  EXPECT_TRUE(MatchConfigFromJson(firasim) == c);
  // A key of the preset's set back to the default value is still written, or reading
  // the JSON back would give the preset's.
  c.robot.drive = DriveModel::kFirstOrder;
  EXPECT_TRUE(MatchConfigFromJson(MatchConfigJson(c)) == c) << MatchConfigJson(c);
  // Under the default preset, a later key off its default is written too.
  MatchConfig spin;
  spin.ball.slide_friction = 0.2;
  EXPECT_NE(MatchConfigJson(spin).find("\"slide_friction\":0.2"), std::string::npos);
  EXPECT_TRUE(MatchConfigFromJson(MatchConfigJson(spin)) == spin);
}

TEST(MatchConfigFields, TheRefereeProfileIsWrittenOnlyOffItsDefaultUnderEitherPhysics) {
  // The physics preset sets robot.* and ball.* only: under it, referee.profile at its
  // default stays out of the JSON (configs made before the profile keep their hashes).
  for (const char* physics : {"simurosot_2005", "firasim"}) {
    MatchConfig c;
    SetMatchField(c, "physics", physics);
    EXPECT_EQ(MatchConfigJson(c).find("\"profile\""), std::string::npos) << physics;
    SetMatchField(c, "referee.profile", "fira");
    const std::string j = MatchConfigJson(c);
    EXPECT_NE(j.find("\"profile\":\"fira\""), std::string::npos) << j;
    EXPECT_TRUE(MatchConfigFromJson(j) == c) << physics;
  }
}

}  // namespace
}  // namespace pitchlab
