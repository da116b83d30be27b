// Key tables (experiments/config/key_table.h): one declaration per key reads the TOML
// section (defaults, types, ranges, unknown keys), resolves it in table order, and turns
// a flag's text into TOML values.
#include "experiments/config/key_table.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pitchlab {
namespace {

struct Section {
  std::int64_t count = 0;
  int small = 0;
  double weight = 0.0, share = 0.0;
  bool on = false;
  std::string name, mode, note;
  std::vector<std::string> specs;
};

const KeyTable<Section>& Table() {
  static const KeyTable<Section> t = [] {
    KeyTable<Section> k;
    k.Integer("count", &Section::count, std::int64_t{3}, 1, 10, "how many");
    k.Integer("small", &Section::small, 2, 0, 5, "a small int");
    k.Number("weight", &Section::weight, 0.5, 0.0, 1.0, "a weight");
    k.Positive("share", &Section::share, 1.0, 100.0, "above zero");
    k.Bool("on", &Section::on, false, "a switch");
    k.String("name", &Section::name, "x", "a name");
    k.Choice("mode", &Section::mode, "grid", {"grid", "lhs"}, "a design");
    k.String("note", &Section::note, "", "omitted while empty")
        .Omit([](const Section& s) { return s.note.empty(); });
    k.SpecList("specs", &Section::specs, 0, "strategy specs");
    return k;
  }();
  return t;
}

Section Read(const std::string& text) {
  const toml::table t = ParseTomlOrThrow(text, "t.toml");
  const TomlSection s("t.toml", t, "sec");
  Section out;
  Table().Read(s, KeyContext{}, out);
  return out;
}

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(KeyTable, DefaultsWhenAbsentAndValuesWhenGiven) {
  const Section d = Read("");
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.small, 2);
  EXPECT_EQ(d.weight, 0.5);
  EXPECT_EQ(d.share, 1.0);
  EXPECT_FALSE(d.on);
  EXPECT_EQ(d.name, "x");
  EXPECT_EQ(d.mode, "grid");
  EXPECT_TRUE(d.specs.empty());
  const Section v = Read(
      "count = 7\nsmall = 5\nweight = 1\nshare = 0.25\non = true\nname = \"n\"\nmode = "
      "\"lhs\"\nspecs = [\"chaser\", \"wall\"]\n");
  EXPECT_EQ(v.count, 7);
  EXPECT_EQ(v.small, 5);
  EXPECT_EQ(v.weight, 1.0);
  EXPECT_EQ(v.share, 0.25);
  EXPECT_TRUE(v.on);
  EXPECT_EQ(v.name, "n");
  EXPECT_EQ(v.mode, "lhs");
  EXPECT_EQ(v.specs, (std::vector<std::string>{"chaser", "wall"}));
}

TEST(KeyTable, EveryKeyIsCheckedWithItsPositionAndRange) {
  EXPECT_EQ(ErrorOf("count = 11\n"),
            "t.toml:1:9: key 'sec.count': must be an integer in [1, 10], got 11");
  EXPECT_EQ(ErrorOf("small = 1.5\n"),
            "t.toml:1:9: key 'sec.small': must be an integer in [0, 5], got a float");
  EXPECT_EQ(ErrorOf("weight = 2\n"),
            "t.toml:1:10: key 'sec.weight': must be a number in [0, 1], got 2");
  EXPECT_EQ(ErrorOf("share = 0\n"),
            "t.toml:1:9: key 'sec.share': must be in (0, 100], got 0");
  EXPECT_NE(ErrorOf("on = 1\n").find("key 'sec.on'"), std::string::npos);
  EXPECT_NE(ErrorOf("mode = \"lhss\"\n").find("did you mean 'lhs'"), std::string::npos);
  EXPECT_NE(ErrorOf("specs = [\"chasr\"]\n").find("chaser"),
            std::string::npos);  // suggestion
  const std::string unknown = ErrorOf("counts = 1\n");
  EXPECT_NE(unknown.find("counts"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'count'"), std::string::npos) << unknown;
}

TEST(KeyTable, TheResolvedObjectFollowsTheTableAndLeavesOutOmittedKeys) {
  const nlohmann::ordered_json j = Table().Json(Read("name = \"n\"\n"));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"count", "small", "weight", "share", "on",
                                            "name", "mode", "specs"}));
  Section s = Read("note = \"kept\"\n");
  EXPECT_EQ(Table().Json(s)["note"], "kept");
}

TEST(KeyTable, KeysDescribeThemselves) {
  const auto& e = Table().entries();
  EXPECT_EQ(e[0].info.Allowed(), "an integer in [1, 10]");
  EXPECT_EQ(e[3].info.Allowed(), "a number in (0, 100]");
  EXPECT_EQ(e[6].info.Allowed(), "one of grid, lhs");
  EXPECT_EQ(e[0].info.default_text, "3");
  EXPECT_EQ(e[5].info.default_text, "\"x\"");
  EXPECT_EQ(e[0].info.FlagName(), "--count");
  KeyInfo under;
  under.name = "budget_games";
  EXPECT_EQ(under.FlagName(), "--budget-games");
}

TEST(KeyTable, FlagTextBecomesTomlValues) {
  const auto& e = Table().entries();
  EXPECT_EQ(DefaultFlagForm(e[0].info, "7")[0].toml, "7");
  EXPECT_EQ(DefaultFlagForm(e[5].info, "a b")[0].toml, "\"a b\"");
  const auto specs = DefaultFlagForm(e[8].info, " chaser ; principle(k1=0.8) ");
  EXPECT_EQ(specs[0].toml, "[\"chaser\", \"principle(k1=0.8)\"]");
  // An empty item is an error, never a spec dropped in silence.
  EXPECT_THROW(DefaultFlagForm(e[8].info, "chaser;;wall"), std::invalid_argument);
  EXPECT_THROW(DefaultFlagForm(e[8].info, ""), std::invalid_argument);
  EXPECT_THROW(DefaultFlagForm(e[8].info, ";"), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
