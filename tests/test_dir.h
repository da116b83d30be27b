// What the end-to-end tests share: a fresh folder per test, and a substring check for
// messages.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace pitchlab::testing {

// BINARY_DIR/test_tmp/GROUP/TEST_NAME, emptied and created.
inline std::filesystem::path FreshTestDir(const std::string& group) {
  const std::filesystem::path dir =
      std::filesystem::path(PITCHLAB_BINARY_DIR) / "test_tmp" / group /
      ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace pitchlab::testing
