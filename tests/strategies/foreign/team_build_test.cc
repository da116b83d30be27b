// `pitchlab simurosot build`: synthetic old-style team sources (tests/experiments/
// simurosot_sources/README.md) build unchanged and play, or fail with explanations
// that name FILE:LINE and what to change.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/match.h"
#include "strategies/core/registry.h"
#include "tests/cli_runner.h"

namespace pitchlab {
namespace {

std::string Sources(const std::string& team) {
  return std::string(PITCHLAB_SOURCE_DIR) +
         "/tests/strategies/foreign/simurosot_sources/" + team;
}

std::string OutDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pitchlab_team_build_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

testing::CliResult Build(const std::string& team, const std::string& lib) {
  return testing::RunPitchlab("simurosot build " + Sources(team) + " -o " + lib, true);
}

bool Has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(TeamBuild, AnOldStyleTeamBuildsUnchangedAndPlays) {
  const std::string dir = OutDir("old");
  const std::string lib = dir + "/team.so";
  const testing::CliResult r = Build("old_team", lib);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(Has(r.out, "built " + lib + " from 3 source file(s)")) << r.out;
  EXPECT_TRUE(Has(r.out, "geometry.h -> Geometry.h")) << r.out;  // the case alias
  EXPECT_TRUE(std::filesystem::exists(lib + ".build.log"));

  MatchConfig config;
  config.half_duration = 3.0;
  const std::unique_ptr<Strategy> team = MakeStrategy("simurosot(lib=\"" + lib + "\")");
  const std::unique_ptr<Strategy> idle = MakeStrategy("idle");
  Match match(config, *team, *idle, 1);
  const MatchResult result = match.Run();
  EXPECT_FALSE(result.forfeit.has_value()) << result.forfeit->reason;
  EXPECT_EQ(result.ticks, 360);
  std::filesystem::remove_all(dir);
}

// Two teams of one library file in one process (isolate=none) each have their own
// statics, also those of inline functions (built with -fno-gnu-unique).
TEST(TeamBuild, InlineFunctionStaticsStayPrivateToEachCopyInOneProcess) {
  const std::string dir = OutDir("inline_static");
  const std::string lib = dir + "/team.so";
  const testing::CliResult r = Build("inline_static_team", lib);
  ASSERT_EQ(r.exit_code, 0) << r.out;

  MatchConfig config;
  config.half_duration = 1.0;
  const std::string spec = "simurosot(lib=\"" + lib + "\",isolate=none)";
  const std::unique_ptr<Strategy> home = MakeStrategy(spec);
  const std::unique_ptr<Strategy> away = MakeStrategy(spec);
  Match match(config, *home, *away, 1);
  const MatchResult result = match.Run();
  EXPECT_FALSE(result.forfeit.has_value()) << result.forfeit->reason;
  std::filesystem::remove_all(dir);
}

TEST(TeamBuild, KnownOldCompilerProblemsAreExplainedWithFileAndLine) {
  const std::string dir = OutDir("broken");
  const std::string lib = dir + "/team.so";
  const testing::CliResult r = Build("broken_team", lib);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Has(r.out, "could not build " + lib)) << r.out;
  EXPECT_TRUE(Has(r.out,
                  "Strategy.cpp:4: `static record ...` declares 'record' without a "
                  "type"))
      << r.out;
  EXPECT_TRUE(Has(r.out, "Write `static int record ...`")) << r.out;
  EXPECT_TRUE(Has(r.out,
                  "Strategy.cpp:14: 'i' is used after the for loop that declares it "
                  "(line 10)"))
      << r.out;
  EXPECT_TRUE(Has(r.out,
                  "Shell.cpp:1: #include \"..\\StrategyShell\\RobotSoccer.h\" is a "
                  "Windows path"))
      << r.out;
  EXPECT_TRUE(Has(r.out, "Timer.cpp:5: 'GetTickCount' is a Windows")) << r.out;
  // 'record' being unknown later is a consequence, not another problem.
  EXPECT_FALSE(Has(r.out, "'record' was not declared")) << r.out;
  EXPECT_TRUE(Has(r.out, "did not compile: Shell.cpp Strategy.cpp Timer.cpp")) << r.out;
  EXPECT_FALSE(std::filesystem::exists(lib));
  std::filesystem::remove_all(dir);
}

TEST(TeamBuild, ATeamsOwnHeaderWithTheSimulatorsLayoutBuilds) {
  const std::string dir = OutDir("own_header");
  const testing::CliResult r = Build("own_header_team", dir + "/team.so");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(TeamBuild, ATeamsOwnHeaderWithAnotherLayoutIsRefused) {
  const std::string dir = OutDir("bad_layout");
  const testing::CliResult r = Build("bad_layout_team", dir + "/team.so");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Has(r.out,
                  "Strategy.h: this header of the team's own declares Environment with "
                  "a layout other than the simulator's (Environment.opponent must be "
                  "at byte 240)"))
      << r.out;
  std::filesystem::remove_all(dir);
}

TEST(TeamBuild, EntryPointsWithoutCLinkageAreRefusedWithTheReason) {
  const std::string dir = OutDir("no_extern_c");
  const testing::CliResult r = Build("no_extern_c_team", dir + "/team.so");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Has(r.out, "has 'Create' only under a C++ name: declare it extern \"C\""))
      << r.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pitchlab
