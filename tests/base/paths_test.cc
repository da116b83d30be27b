// Base folders (base/paths.h): a relative path is read from the folder of the file
// that names it, an absolute one as it is, and no base means the current directory.
#include "base/paths.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

TEST(PathInBaseTest, JoinsOnlyRelativePaths) {
  EXPECT_EQ(PathInBase("", "a/b.toml"), "a/b.toml");
  EXPECT_EQ(PathInBase("/cfg", "/abs/b.toml"), "/abs/b.toml");
  EXPECT_EQ(PathInBase("/cfg", ""), "");
  EXPECT_EQ(PathInBase("/cfg", "b.toml"), "/cfg/b.toml");
}

TEST(PathInBaseTest, NormalisesTheJoinedPathLexically) {
  EXPECT_EQ(PathInBase("/cfg/experiments", "../results/b.toml"), "/cfg/results/b.toml");
  EXPECT_EQ(PathInBase("/cfg", "./b.toml"), "/cfg/b.toml");
  EXPECT_EQ(PathInBase("cfg/", "x//b.toml"), "cfg/x/b.toml");
}

TEST(BaseDirOfTest, IsTheAbsoluteFolderOfTheFile) {
  EXPECT_EQ(BaseDirOf(""), "");
  EXPECT_EQ(BaseDirOf("/a/b/c.toml"), "/a/b");
  EXPECT_EQ(BaseDirOf("/a/./b/../c.toml"), "/a");
  EXPECT_EQ(BaseDirOf("c.toml"), fs::current_path().lexically_normal().string());
  EXPECT_EQ(BaseDirOf("sub/c.toml"),
            (fs::current_path() / "sub").lexically_normal().string());
}

}  // namespace
}  // namespace pitchlab
