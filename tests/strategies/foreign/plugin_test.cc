// Team libraries that declare their own parameters and labels: the example C++ plugin
// (strategies/examples/keeper_striker) and the SimuroSot sample
// (strategies/examples/sample_team/ sample_team.c). Their tables are read when a spec is
// resolved: arguments are checked against them, WithValues and the canonical/resolved
// texts work as for a built-in team, labels are reported, and a plugin that fails
// forfeits only its game in both isolation modes.
#include <gtest/gtest.h>

#include <string>

#include "engine/match.h"
#include "strategies/core/registry.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

const std::string kExample = PITCHLAB_EXAMPLE_PLUGIN_SO;

std::string PluginSpec(const std::string& args = "") {
  return "plugin(lib=\"" + kExample + "\"" + args + ")";
}

std::string FailingPlugin(const std::string& name) {
  return "plugin(lib=\"" + std::string(PITCHLAB_TEST_TEAMS_DIR) + "/plugin_" + name +
         ".so\")";
}

MatchResult Play(const std::string& home, const std::string& away, double half = 3.0) {
  MatchConfig config;
  config.half_duration = half;
  const auto h = MakeStrategy(home);
  const auto a = MakeStrategy(away);
  Match match(config, *h, *a, 5);
  return match.Run();
}

std::string ErrorOf(const std::string& spec) {
  try {
    ResolveStrategy(spec);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PluginTest, TheLibrarysTableIsTheSpecsTable) {
  const StrategyDef d = ResolveStrategy(PluginSpec(",speed=2"));
  ASSERT_NE(d.info->params->Find("approach"), nullptr);
  EXPECT_TRUE(d.info->params->Find("approach")->tunable);
  EXPECT_EQ(d.values.GetDouble("speed"), 2.0);
  EXPECT_EQ(d.values.GetDouble("approach"), 0.12);  // the library's default
  EXPECT_NE(d.resolved.find("lib_hash=fnv1a64:"), std::string::npos);
  EXPECT_NE(d.resolved.find("approach=0.12"), std::string::npos);
  EXPECT_NE(d.canonical.find(",speed=2)"), std::string::npos);
  // Typed values, not text: a sweep point or a tuning candidate.
  const StrategyDef w = WithValues(d, {{"approach", 0.2}});
  EXPECT_NE(w.canonical.find("approach=0.2"), std::string::npos);
  EXPECT_EQ(ResolveStrategy(w.canonical).resolved, w.resolved);
}

TEST(PluginTest, ArgumentsAreCheckedAgainstTheLibrarysTable) {
  EXPECT_NE(ErrorOf(PluginSpec(",sped=2")).find("did you mean 'speed'"),
            std::string::npos)
      << ErrorOf(PluginSpec(",sped=2"));
  EXPECT_NE(ErrorOf(PluginSpec(",speed=9")).find("[0.3, 2.9]"), std::string::npos);
  const std::string sample = testing::SampleTeamLibrary();
  EXPECT_NE(ErrorOf("plugin(lib=\"" + sample + "\")").find("play it as simurosot"),
            std::string::npos);
  EXPECT_NE(ErrorOf("simurosot(lib=\"" + kExample + "\")").find("play it as plugin"),
            std::string::npos);
}

TEST(PluginTest, ASimuroSotLibraryDeclaresItsThresholds) {
  const std::string sample = testing::SampleTeamLibrary();
  const std::string spec = "simurosot(lib=\"" + sample + "\",behind_ball=6)";
  const StrategyDef d = ResolveStrategy(spec);
  EXPECT_EQ(d.values.GetDouble("behind_ball"), 6.0);
  EXPECT_NE(ErrorOf("simurosot(lib=\"" + sample + "\",line=20)").find("behind_ball"),
            std::string::npos);
  // The value reaches the library: another game than at the default.
  const std::string base = "simurosot(lib=\"" + sample + "\")";
  EXPECT_NE(Play(spec, "chaser").hash, Play(base, "chaser").hash);
  const LabelSet labels = d.Make()->Labels();
  EXPECT_EQ(labels.roles, (std::vector<std::string>{"keeper", "chaser"}));
}

TEST(PluginTest, LabelsAreReported) {
  const auto team = MakeStrategy(PluginSpec());
  EXPECT_EQ(team->Labels().modes, (std::vector<std::string>{"defend", "attack"}));
  EXPECT_EQ(team->Labels().roles.size(), 3u);
  const MatchResult r = Play(PluginSpec(), "chaser");
  EXPECT_FALSE(r.forfeit.has_value());
}

TEST(PluginTest, BothIsolationModesPlayTheSameGame) {
  EXPECT_EQ(Play(PluginSpec(), "chaser").hash,
            Play(PluginSpec(",isolate=none"), "chaser").hash);
  // A parameter changes the game.
  EXPECT_NE(Play(PluginSpec(), "chaser").hash,
            Play(PluginSpec(",speed=0.8"), "chaser").hash);
}

TEST(PluginTest, APluginThatFailsForfeitsItsGame) {
  struct Case {
    const char* name;
    const char* reason;
    const char* isolate;
  };
  for (const Case& c : {Case{"segfault", "Decide: killed by signal SIGSEGV", ""},
                        Case{"throw", "Decide threw std::runtime_error: tick 30", ""},
                        Case{"throw", "Decide threw std::runtime_error: tick 30", "none"},
                        Case{"loop", "Decide: no answer within 0.2 s", ""},
                        Case{"nan",
                             "Decide returned a wheel command that is not a finite "
                             "number (wheels[2] = {0.5, nan}, call 31)",
                             ""},
                        Case{"nan", "not a finite number", "none"}}) {
    std::string spec = FailingPlugin(c.name);
    spec.pop_back();
    spec += std::string(*c.isolate ? ",isolate=none" : "") +
            (std::string(c.name) == "loop" ? ",call_timeout=0.2" : "") + ")";
    const MatchResult r = Play("chaser", spec);
    ASSERT_TRUE(r.forfeit.has_value()) << spec;
    EXPECT_EQ(r.forfeit->team, kAway);
    EXPECT_EQ(r.forfeit->tick, 30);
    EXPECT_NE(r.forfeit->reason.find(c.reason), std::string::npos) << r.forfeit->reason;
  }
  EXPECT_FALSE(Play("chaser", FailingPlugin("plain")).forfeit.has_value());
}

}  // namespace
}  // namespace pitchlab
