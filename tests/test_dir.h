// What the end-to-end tests share: a fresh folder per test, configs written into it,
// and a substring check for messages.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

// DIR/NAME.toml holding `text`; returns its path (a config for an end-to-end run).
inline std::string WriteConfig(const std::filesystem::path& dir, const std::string& name,
                               const std::string& text) {
  const std::filesystem::path p = dir / (name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace pitchlab::testing
