// Manifest pieces and Markdown helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/report/manifest.h"
#include "experiments/report/markdown.h"

namespace pitchlab {
namespace {

TEST(ReportManifest, ConfigHashIsFnv1aOfCompactJson) {
  // FNV-1a 64 of "{}" computed by hand: offset basis, xor '{' and '}' with the prime.
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : std::string("{}")) h = (h ^ c) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(ConfigHash(nlohmann::ordered_json::object()), buf);
  EXPECT_NE(ConfigHash({{"pairs", 1}}), ConfigHash({{"pairs", 2}}));
}

TEST(ReportManifest, GitStateOutsideACheckoutIsUnknown) {
  const auto j = GitState("/");
  EXPECT_EQ(j["commit"], "unknown");
  EXPECT_EQ(j["dirty"], "unknown");
}

TEST(ReportManifest, DependencyVersionsAreAllThere) {
  const auto j = DependencyVersions();
  for (const char* k :
       {"box2d", "eigen", "nlopt", "tbb", "tomlplusplus", "fmt", "nlohmann_json"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_NE(j[k].get<std::string>().find('.'), std::string::npos) << k;
  }
  // Box2D 2.4.1 itself reports b2_version 2.4.0 (its source never bumped it).
  EXPECT_EQ(j["box2d"].get<std::string>().rfind("2.4.", 0), 0u);
  EXPECT_GE(MachineInfo()["cores"].get<int>(), 1);
}

TEST(ReportMarkdown, TablesAndIntervals) {
  EXPECT_EQ(MarkdownTable({"a", "b"}, {{"x|y", "1"}}),
            "| a | b |\n|---|---:|\n| x\\|y | 1 |\n");
  nlohmann::ordered_json m = {{"mean", 1.234}, {"ci95", {0.5, nullptr}}};
  EXPECT_EQ(WithInterval(m), "1.23 [0.50, inf]");
  EXPECT_EQ(Fixed2(NAN), "n/a");
}

// A zero-width interval (every sample alike) is not printed as one: "[0.00, 0.00]"
// would read as certainty. Any other interval prints as before.
TEST(ReportMarkdown, AZeroWidthIntervalSaysWhy) {
  const nlohmann::ordered_json none = {{"mean", 100.0}, {"ci95", {100.0, 100.0}}};
  EXPECT_EQ(WithInterval(none), "100.00 (every sample alike: no spread to estimate)");
  EXPECT_EQ(WithInterval(0.0, {0.0, 0.0}),
            "0.00 (every sample alike: no spread to estimate)");
  EXPECT_EQ(WithInterval(0.5, {0.5, 0.5000001}), "0.50 [0.50, 0.50]");
  EXPECT_EQ(WithInterval(1.0, {nullptr, nullptr}), "1.00 [-inf, inf]");
  const nlohmann::ordered_json enc = {{"score", 0.5}, {"score_ci95", {0.5, 0.5}}};
  EXPECT_EQ(WithIntervalOf(enc, "score"),
            "0.50 (every sample alike: no spread to estimate)");
}

}  // namespace
}  // namespace pitchlab
