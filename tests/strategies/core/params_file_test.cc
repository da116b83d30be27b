// params=FILE.toml: loading, precedence over defaults, override by the spec, and the
// errors with file, line, column and key.
#include "strategies/core/params_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "strategies/core/registry.h"
#include "strategies/skills/skill_params.h"

namespace pitchlab {
namespace {

// Writes `text` to a file named `name` under the test temp dir; returns its path.
std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "pitchlab_params_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string MakeError(const std::string& spec) {
  try {
    MakeStrategy(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(ParamsFileTest, FlatFileSetsValuesAndSpecArgumentsOverrideThem) {
  const std::string path = WriteFile(
      "flat.toml", "kick_speed = 2.0\nkeeper_line = 0.08\nwall_guard = false\n");
  auto s = MakeStrategy("chaser(params=" + path + ")");
  EXPECT_EQ(s->params().GetDouble("kick_speed"), 2.0);
  EXPECT_EQ(s->params().GetDouble("keeper_line"), 0.08);
  EXPECT_FALSE(s->params().GetBool("wall_guard"));
  EXPECT_EQ(s->params().GetDouble("max_speed"), SkillParams{}.max_speed);  // a default
  EXPECT_EQ(s->Name(), "chaser(params=" + path + ")");

  // Explicit arguments win, wherever they stand relative to params=.
  for (const std::string& spec : {"chaser(params=" + path + ",kick_speed=1.5)",
                                  "chaser(kick_speed=1.5,params=" + path + ")"}) {
    auto o = MakeStrategy(spec);
    EXPECT_EQ(o->params().GetDouble("kick_speed"), 1.5) << spec;
    EXPECT_EQ(o->params().GetDouble("keeper_line"), 0.08) << spec;
    EXPECT_EQ(o->Name(), "chaser(params=" + path + ",kick_speed=1.5)");
  }
  // The resolved spec inlines the file: it needs the file no more.
  const std::string resolved = ResolveSpec("chaser(params=" + path + ")");
  EXPECT_FALSE(Contains(resolved, "params=")) << resolved;
  EXPECT_TRUE(Contains(resolved, "keeper_line=0.08,")) << resolved;
  EXPECT_EQ(MakeStrategy(resolved)->params(), s->params());
}

TEST(ParamsFileTest, ParamsTableIsReadAndOtherKeysIgnored) {
  const std::string path = WriteFile("table.toml",
                                     "objective = 'goal difference'\n"
                                     "[meta]\ngenerations = 12\n"
                                     "[params]\ninterval = 7\nspeed_scale = 0.25\n");
  auto s = MakeStrategy("random(params=" + path + ")");
  EXPECT_EQ(s->params().GetInt("interval"), 7);
  EXPECT_EQ(s->params().GetDouble("speed_scale"), 0.25);
}

TEST(ParamsFileTest, IntegersAreAcceptedForDoubles) {
  const std::string path = WriteFile("int.toml", "kick_speed = 2\n");
  EXPECT_EQ(MakeStrategy("chaser(params=" + path + ")")->params().GetDouble("kick_speed"),
            2.0);
}

TEST(ParamsFileTest, ErrorsNameFileLineColumnAndKey) {
  const std::string unknown =
      WriteFile("unknown.toml", "kick_speed = 2.0\nkick_sped = 2\n");
  std::string m = MakeError("chaser(params=" + unknown + ")");
  EXPECT_TRUE(
      Contains(m, unknown + ":2:1: strategy 'chaser' has no parameter 'kick_sped'"))
      << m;
  EXPECT_TRUE(m.ends_with("did you mean 'kick_speed'?")) << m;
  EXPECT_TRUE(m.starts_with("spec 'chaser(params=" + unknown + ")' at column 15: ")) << m;

  const std::string range = WriteFile("range.toml", "# tuned\n\nkick_speed = 9.0\n");
  EXPECT_TRUE(Contains(MakeError("chaser(params=" + range + ")"),
                       range +
                           ":3:14: strategy 'chaser': parameter 'kick_speed' must be a "
                           "number in [0.2, 3] (m/s), got 9"));

  const std::string type = WriteFile("type.toml", "kick_speed = \"fast\"\n");
  EXPECT_TRUE(Contains(MakeError("chaser(params=" + type + ")"),
                       type +
                           ":1:14: strategy 'chaser': parameter 'kick_speed' must be a "
                           "number in [0.2, 3] (m/s), got the string 'fast'"));

  const std::string integer = WriteFile("integer.toml", "interval = 2.5\n");
  EXPECT_TRUE(Contains(MakeError("random(params=" + integer + ")"),
                       integer +
                           ":1:12: strategy 'random': parameter 'interval' must be an "
                           "integer in [1, 600] (ticks), got the number 2.5"));

  const std::string array = WriteFile("array.toml", "kick_speed = [1, 2]\n");
  EXPECT_TRUE(Contains(MakeError("chaser(params=" + array + ")"),
                       array +
                           ":1:14: strategy 'chaser': parameter 'kick_speed' must be a "
                           "number in [0.2, 3] (m/s), got an array"));

  const std::string syntax =
      WriteFile("syntax.toml", "kick_speed = 2.0\nkeeper_line = = 1\n");
  m = MakeError("chaser(params=" + syntax + ")");
  EXPECT_TRUE(Contains(m, syntax + ":2:")) << m;
  EXPECT_TRUE(Contains(m, "invalid TOML")) << m;

  const std::string not_table = WriteFile("not_table.toml", "params = 3\n");
  EXPECT_TRUE(Contains(MakeError("chaser(params=" + not_table + ")"),
                       not_table + ":1:10: 'params' must be a table"));
}

TEST(ParamsFileTest, MissingFileIsAnIoError) {
  const std::string path = ::testing::TempDir() + "pitchlab_params_does_not_exist.toml";
  try {
    MakeStrategy("chaser(params=" + path + ")");
    FAIL() << "expected std::runtime_error";
  } catch (const std::invalid_argument& e) {
    FAIL() << "an unreadable file is an I/O error, not bad input: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot read params file '" + path + "'")) << e.what();
  }
}

TEST(ParamsFileTest, FormattedTomlReadsBackToTheSameValues) {
  ParamValues values = ResolveStrategy("test_wrapper(inner=chaser(kick_speed=2))").values;
  values.Set("weight", 1.0);  // integral: must still come back as a double
  values.Set("label", std::string("a \"quoted\" \\ text"));
  const std::string text = FormatParamsToml(values);
  EXPECT_TRUE(Contains(text, "[params]\n")) << text;
  EXPECT_TRUE(Contains(text, "weight = 1.0\n")) << text;
  const std::string path = WriteFile("roundtrip.toml", text);
  EXPECT_EQ(MakeStrategy("test_wrapper(params=" + path + ")")->params(), values);

  const ParamValues chaser =
      ResolveStrategy("chaser(keeper_line=0.1,wall_guard=false)").values;
  const std::string chaser_path =
      WriteFile("roundtrip_chaser.toml", FormatParamsToml(chaser));
  EXPECT_EQ(MakeStrategy("chaser(params=" + chaser_path + ")")->params(), chaser);
}

}  // namespace
}  // namespace pitchlab
