// Paths in a spec read from its base folder (strategies/core/registry.h): a params= file
// and a lib= library beside a config are found whatever the current directory, an
// absolute path ignores the base, no base means the current directory, and the
// definition's texts keep the path as written (never the base folder).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// TEMP/pitchlab_base_dir/TEST_NAME, emptied, holding p.toml (keeper_line = 0.08). Never
// the current directory of the test, so only the base folder can find p.toml.
fs::path FolderWithParams() {
  const fs::path dir = fs::path(::testing::TempDir()) / "pitchlab_base_dir" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "keeper_line = 0.08\nkick_speed = 2.0\n";
  EXPECT_FALSE(fs::exists("p.toml")) << "the test's current directory holds a p.toml";
  return fs::absolute(dir).lexically_normal();
}

TEST(BaseDirTest, AParamsFileIsReadFromTheBaseFolderAndWrittenAsGiven) {
  const fs::path dir = FolderWithParams();
  const StrategyDef d = ResolveStrategy("chaser(params=p.toml)", dir.string());
  EXPECT_EQ(d.values.GetDouble("keeper_line"), 0.08);
  EXPECT_EQ(d.values.GetDouble("kick_speed"), 2.0);
  EXPECT_EQ(d.base_dir, dir.string());
  EXPECT_EQ(d.params_file, "p.toml");
  EXPECT_EQ(d.canonical, "chaser(params=p.toml)");
  EXPECT_EQ(d.Make()->Name(), "chaser(params=p.toml)");
  // The resolved text is the file's content, the same as with the absolute path, and
  // names no folder.
  EXPECT_EQ(d.resolved,
            ResolveStrategy("chaser(params=" + (dir / "p.toml").string() + ")").resolved);
  EXPECT_FALSE(Contains(d.resolved, dir.string())) << d.resolved;
  EXPECT_TRUE(Contains(d.resolved, "keeper_line=0.08,")) << d.resolved;
  // A definition made from it by values keeps its base (a sweep point, a candidate).
  const StrategyDef w = WithValues(d, {{"kick_speed", 1.5}});
  EXPECT_EQ(w.base_dir, dir.string());
  EXPECT_EQ(ResolveStrategy(w.canonical, dir.string()).resolved, w.resolved);
}

TEST(BaseDirTest, WithoutABaseARelativePathIsReadFromTheCurrentDirectory) {
  FolderWithParams();
  try {
    ResolveStrategy("chaser(params=p.toml)");
    FAIL() << "p.toml is not in the current directory";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot read params file 'p.toml'")) << e.what();
  }
}

TEST(BaseDirTest, AnAbsolutePathIgnoresTheBase) {
  const fs::path dir = FolderWithParams();
  const StrategyDef d = ResolveStrategy(
      "chaser(params=" + (dir / "p.toml").string() + ")", "/no/such/folder");
  EXPECT_EQ(d.values.GetDouble("keeper_line"), 0.08);
}

TEST(BaseDirTest, AMissingFileIsNamedAsTried) {
  try {
    ResolveStrategy("chaser(params=p.toml)", "/no/such/folder");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot read params file '/no/such/folder/p.toml'"))
        << e.what();
    EXPECT_TRUE(Contains(e.what(), "spec 'chaser(params=p.toml)'")) << e.what();
  }
}

TEST(BaseDirTest, ANestedSpecUsesTheSameBase) {
  const fs::path dir = FolderWithParams();
  const StrategyDef d =
      ResolveStrategy("test_wrapper(inner=chaser(params=p.toml))", dir.string());
  EXPECT_EQ(d.values.GetStrategy("inner"), "chaser(params=p.toml)");
  EXPECT_TRUE(Contains(d.resolved, "keeper_line=0.08,")) << d.resolved;
  EXPECT_FALSE(Contains(d.resolved, dir.string())) << d.resolved;
}

TEST(BaseDirTest, ALibraryIsReadFromTheBaseFolderAndPlaysTheSameGame) {
  const fs::path dir = FolderWithParams();
  fs::copy_file(PITCHLAB_EXAMPLE_PLUGIN_SO, dir / "team.so");
  const StrategyDef rel = ResolveStrategy("plugin(lib=team.so,speed=2)", dir.string());
  const StrategyDef abs =
      ResolveStrategy("plugin(lib=\"" + (dir / "team.so").string() + "\",speed=2)");
  EXPECT_EQ(rel.canonical, "plugin(lib=team.so,speed=2)");
  EXPECT_TRUE(Contains(rel.resolved, "lib=team.so,")) << rel.resolved;
  EXPECT_FALSE(Contains(rel.resolved, dir.string())) << rel.resolved;
  EXPECT_EQ(rel.values.GetString("lib_hash"), abs.values.GetString("lib_hash"));
  EXPECT_EQ(rel.values.GetString("lib"), "team.so");       // as written
  EXPECT_NE(rel.info->params->Find("approach"), nullptr);  // the library's own table

  MatchConfig config;
  config.half_duration = 2.0;
  const StrategyDef chaser = ResolveStrategy("chaser");
  auto play = [&](const StrategyDef& d) {
    const auto h = d.Make();
    const auto a = chaser.Make();
    return Match(config, *h, *a, 3).Run();
  };
  const MatchResult r = play(rel);
  EXPECT_FALSE(r.forfeit.has_value()) << r.forfeit->reason;
  EXPECT_EQ(r.hash, play(abs).hash);

  try {
    ResolveStrategy("plugin(lib=team.so)", "/no/such/folder");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "library '/no/such/folder/team.so' does not exist"))
        << e.what();
  }
}

}  // namespace
}  // namespace pitchlab
