// Golden match hashes, kept as data per toolchain: tests/engine/golden/hashes.json maps
// a toolchain id (engine/toolchain.h) to the hash of every golden scenario
// (tests/engine/scenarios.h). On a toolchain with an entry every scenario must match;
// on one without, the test fails and prints the id and the refresh command. With
// PITCHLAB_REFRESH_GOLDEN=1 it rewrites this toolchain's entry (and only it) and
// passes. When a refresh is legitimate: tests/engine/golden/README.md.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "base/text_file.h"
#include "engine/toolchain.h"
#include "tests/engine/scenarios.h"
#include "tests/engine/tick_diff.h"

namespace pitchlab {
namespace {

// nlohmann::json keeps object keys in a std::map, so they are always written sorted.
using json = nlohmann::json;
using Hashes = std::map<std::string, std::uint64_t>;  // scenario name -> match hash

constexpr char kRefreshVariable[] = "PITCHLAB_REFRESH_GOLDEN";

std::string GoldenPath() {
  return std::string(PITCHLAB_SOURCE_DIR) + "/tests/engine/golden/hashes.json";
}

std::string RefreshCommand() {
  return std::string(kRefreshVariable) + "=1 " + PITCHLAB_BINARY_DIR +
         "/tests/engine_tests --gtest_filter='Golden*'";
}

bool RefreshRequested() {
  const char* v = std::getenv(kRefreshVariable);
  return v != nullptr && std::string(v) == "1";
}

Hashes ScenarioHashes() {
  Hashes hashes;
  for (const testing::Scenario& s : testing::GoldenScenarios()) {
    hashes[s.name] = testing::PlayChasers(s.config, s.seed, /*record=*/false).result.hash;
  }
  return hashes;
}

// The data file; an empty object when there is none yet.
json ReadGoldenFile(const std::string& path) {
  if (!std::filesystem::exists(path)) return json::object();
  return json::parse(ReadTextFile(path, "golden hashes"));
}

// The one byte-for-byte form of the file: sorted keys, 2-space indent, final newline.
std::string GoldenText(const json& file) { return file.dump(2) + "\n"; }

// `file` with the entry of `toolchain` replaced by `hashes`; other entries unchanged.
json WithEntry(json file, const std::string& toolchain, const Hashes& hashes) {
  json entry = json::object();
  for (const auto& [name, hash] : hashes) entry[name] = testing::Hex(hash);
  file[toolchain] = entry;
  return file;
}

std::string StoredToolchains(const json& file) {
  std::string list;
  for (const auto& [id, entry] : file.items()) list += "\n  " + id;
  return list.empty() ? " none" : list;
}

std::string StoredHash(const json& stored) {
  return stored.is_string() ? stored.get<std::string>() : stored.dump();
}

// Why `hashes` do not match the entry of `toolchain` in `file`; "" when they do.
std::string GoldenFailures(const json& file, const std::string& toolchain,
                           const Hashes& hashes) {
  if (!file.contains(toolchain)) {
    return "No golden hashes for this toolchain:\n  " + toolchain + "\nin " +
           GoldenPath() + ", which has:" + StoredToolchains(file) +
           "\nIf this is a new compiler, Box2D, C library or CPU (see "
           "tests/engine/golden/README.md), record its hashes with:\n  " +
           RefreshCommand() + "\nand commit the file, naming the toolchain.";
  }
  const json& entry = file.at(toolchain);
  std::string failures;
  for (const auto& [name, hash] : hashes) {
    if (!entry.contains(name)) {
      failures +=
          "scenario " + name + ": no stored hash (now " + testing::Hex(hash) + ")\n";
    } else if (entry.at(name) != testing::Hex(hash)) {
      failures += "scenario " + name + ": hash is now " + testing::Hex(hash) +
                  ", golden " + StoredHash(entry.at(name)) + "\n";
    }
  }
  for (const auto& [name, stored] : entry.items()) {
    if (hashes.count(name) == 0) failures += "scenario " + name + ": no such scenario\n";
  }
  if (failures.empty()) return "";
  return "Golden hashes differ for toolchain " + toolchain + ":\n" + failures +
         "On the toolchain they were recorded with, this means our own behaviour "
         "changed: a determinism bug, or an intended change that the commit must state "
         "(see tests/engine/golden/README.md). Only then refresh, with:\n  " +
         RefreshCommand();
}

// What a refresh changes in the entry of `toolchain`, one line per scenario.
std::string RefreshReport(const json& file, const std::string& toolchain,
                          const Hashes& hashes) {
  const json entry = file.contains(toolchain) ? file.at(toolchain) : json::object();
  std::ostringstream out;
  out << "Refreshing the golden hashes of " << toolchain << " in " << GoldenPath()
      << ":\n";
  for (const auto& [name, hash] : hashes) {
    const std::string now = testing::Hex(hash);
    const std::string was =
        entry.contains(name) ? entry.at(name).get<std::string>() : "none";
    out << "  " << name << ": " << now
        << (was == now ? " (unchanged)" : " (was " + was + ")") << "\n";
  }
  return out.str();
}

TEST(Golden, EveryScenarioMatchesItsHashForThisToolchain) {
  const std::string toolchain = ToolchainId();
  RecordProperty("toolchain", toolchain);
  const Hashes hashes = ScenarioHashes();
  json file = ReadGoldenFile(GoldenPath());
  if (RefreshRequested()) {
    std::cout << RefreshReport(file, toolchain, hashes);
    WriteFileAtomically(GoldenPath(), GoldenText(WithEntry(file, toolchain, hashes)));
    file = ReadGoldenFile(GoldenPath());
  }
  const std::string failures = GoldenFailures(file, toolchain, hashes);
  EXPECT_TRUE(failures.empty()) << failures;
}

TEST(Golden, DataFileIsInTheFormARefreshWrites) {
  const std::string text = ReadTextFile(GoldenPath(), "golden hashes");
  const json file = json::parse(text);
  ASSERT_TRUE(file.is_object());
  // No <regex>: GCC 12 warns falsely inside it, and the sanitizer build uses -Werror.
  const auto is_hex64 = [](const std::string& t) {
    return t.size() == 18 && t.rfind("0x", 0) == 0 &&
           t.find_first_not_of("0123456789abcdef", 2) == std::string::npos;
  };
  for (const auto& [toolchain, entry] : file.items()) {
    ASSERT_TRUE(entry.is_object()) << toolchain;
    for (const auto& [name, hash] : entry.items()) {
      EXPECT_TRUE(hash.is_string() && is_hex64(hash.get<std::string>()))
          << toolchain << " " << name << ": " << hash.dump();
    }
  }
  EXPECT_EQ(text, GoldenText(file))
      << "hashes.json is not in the form a refresh writes (sorted keys, 2-space indent, "
         "final newline)";
}

TEST(Golden, AMissingToolchainFailsWithItsIdAndTheRefreshCommand) {
  const json file =
      WithEntry(json::object(), "gcc-1.0/box2d-2.4.1/glibc-2.0/x86_64-sse2", {{"a", 1}});
  const std::string failures = GoldenFailures(file, "clang-99/elsewhere", {{"a", 1}});
  EXPECT_NE(failures.find("clang-99/elsewhere"), std::string::npos) << failures;
  EXPECT_NE(failures.find(RefreshCommand()), std::string::npos) << failures;
  EXPECT_NE(failures.find("gcc-1.0/box2d-2.4.1/glibc-2.0/x86_64-sse2"), std::string::npos)
      << failures;
}

TEST(Golden, AMismatchFailsWithBothHashes) {
  const json file = WithEntry(json::object(), "t", {{"a", 1}, {"b", 2}, {"gone", 3}});
  EXPECT_EQ(GoldenFailures(file, "t", {{"a", 1}, {"b", 2}, {"gone", 3}}), "");
  const std::string failures =
      GoldenFailures(file, "t", {{"a", 1}, {"b", 5}, {"new", 4}});
  EXPECT_NE(failures.find("scenario b: hash is now 0x0000000000000005, golden "
                          "0x0000000000000002\n"),
            std::string::npos)
      << failures;
  EXPECT_NE(failures.find("scenario new: no stored hash"), std::string::npos) << failures;
  EXPECT_NE(failures.find("scenario gone: no such scenario"), std::string::npos)
      << failures;
  EXPECT_EQ(failures.find("scenario a"), std::string::npos) << failures;
}

TEST(Golden, ARefreshReplacesOnlyThisToolchainsEntryInSortedOrder) {
  json file = WithEntry(json::object(), "z-tool", {{"x", 0x10}});
  file = WithEntry(file, "a-tool", {{"x", 0x20}});
  file = WithEntry(file, "m-tool", {{"old", 1}});
  file = WithEntry(file, "m-tool", {{"b", 0xABCDEF}, {"a", 0x123}});
  EXPECT_EQ(GoldenText(file),
            "{\n"
            "  \"a-tool\": {\n"
            "    \"x\": \"0x0000000000000020\"\n"
            "  },\n"
            "  \"m-tool\": {\n"
            "    \"a\": \"0x0000000000000123\",\n"
            "    \"b\": \"0x0000000000abcdef\"\n"
            "  },\n"
            "  \"z-tool\": {\n"
            "    \"x\": \"0x0000000000000010\"\n"
            "  }\n"
            "}\n");
}

TEST(Golden, ToolchainIdNamesCompilerBox2dLibcAndCpu) {
  const std::string id = ToolchainId();
  RecordProperty("toolchain", id);
  EXPECT_EQ(id, ToolchainId());
  // compiler-version/box2d-X.Y.Z/libc-version/cpu, four non-empty parts.
  std::vector<std::string> parts;
  for (std::size_t at = 0; at <= id.size();) {
    const std::size_t slash = std::min(id.find('/', at), id.size());
    parts.push_back(id.substr(at, slash - at));
    at = slash + 1;
  }
  ASSERT_EQ(parts.size(), 4u) << id;
  for (const std::string& p : parts)
    EXPECT_FALSE(p.empty() || p.find(' ') != std::string::npos) << id;
  EXPECT_TRUE(parts[0].rfind("gcc-", 0) == 0 || parts[0].rfind("clang-", 0) == 0 ||
              parts[0].rfind("cc-", 0) == 0)
      << id;
  EXPECT_EQ(parts[1].rfind("box2d-", 0), 0u) << id;
  EXPECT_TRUE(parts[2].rfind("glibc-", 0) == 0 || parts[2].rfind("libc-", 0) == 0) << id;
#if defined(__GNUC__) && !defined(__clang__)
  const std::string version = __VERSION__;  // e.g. "12.2.0"
  EXPECT_EQ(id.rfind("gcc-" + version.substr(0, version.find(' ')), 0), 0u) << id;
#endif
}

}  // namespace
}  // namespace pitchlab
