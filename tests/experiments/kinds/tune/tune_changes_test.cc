// The "What changed" table of a tuning summary (experiments/kinds/tune/tune_changes.h):
// "at" and "on a bound" in the search's coordinates.
#include "experiments/kinds/tune/tune_changes.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace pitchlab {
namespace {

nlohmann::ordered_json Dim(const std::string& name, double lo, double hi,
                           const char* scale, bool integer, double start) {
  return {{"name", name},   {"lo", lo},           {"hi", hi},
          {"scale", scale}, {"integer", integer}, {"start", start}};
}

nlohmann::ordered_json Summary() {
  nlohmann::ordered_json s;
  s["run"]["tune"] = {Dim("k1", 0.0, 2.0, "linear", false, 1.0),
                      Dim("position_gain", 0.5, 20.0, "log", false, 3.0),
                      Dim("count", 1.0, 9.0, "linear", true, 4.0)};
  return s;
}

// The table's row of `name` (the line starting "| name |").
std::string Row(const std::string& md, const std::string& name) {
  const auto at = md.find("| " + name + " |");
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

TEST(TuneChangesTest, LinearPositionIsLinear) {
  const auto s = Summary();
  EXPECT_DOUBLE_EQ(TuneRangePosition(s["run"]["tune"][0], 0.5), 0.25);
  const std::string md = TuneChangeMarkdown({{"k1", 0.5}}, s);
  const std::string row = Row(md, "k1");
  EXPECT_NE(row.find("| 25% |"), std::string::npos) << md;
  EXPECT_NE(row.find("| no |"), std::string::npos) << md;
}

// position_gain over [0.5, 20] on a log scale: sqrt(0.5 * 20) = 3.162 is the middle
// (linearly it would be 7%); 0.55 is 2.6% of the log range from the low end (linearly
// 0.26%, "on a bound"), so it is not on a bound, and 0.505 (0.27%) is.
TEST(TuneChangesTest, LogScaleIsMeasuredInLogSpace) {
  const auto s = Summary();
  const auto& dim = s["run"]["tune"][1];
  EXPECT_NEAR(TuneRangePosition(dim, std::sqrt(10.0)), 0.5, 1e-12);
  EXPECT_NEAR(TuneRangePosition(dim, 0.5), 0.0, 1e-12);
  EXPECT_NEAR(TuneRangePosition(dim, 20.0), 1.0, 1e-12);
  std::string md = TuneChangeMarkdown({{"position_gain", std::sqrt(10.0)}}, s);
  EXPECT_NE(Row(md, "position_gain").find("| 50% | no |"), std::string::npos) << md;
  EXPECT_NE(Row(md, "position_gain").find("[0.5, 20] log"), std::string::npos) << md;
  md = TuneChangeMarkdown({{"position_gain", 0.55}}, s);
  EXPECT_NE(Row(md, "position_gain").find("| 3% | no |"), std::string::npos) << md;
  md = TuneChangeMarkdown({{"position_gain", 0.505}}, s);
  EXPECT_NE(Row(md, "position_gain").find("| 0% | yes (low) |"), std::string::npos) << md;
  // Near the top: 19 is 98.6% of the log range (linearly 92%, not on a bound).
  md = TuneChangeMarkdown({{"position_gain", 19.0}}, s);
  EXPECT_NE(Row(md, "position_gain").find("| 99% | yes (high) |"), std::string::npos)
      << md;
}

// Integers by their value: the range's ends are 0% and 100% (on a bound), 5 of 1..9 is
// the middle.
TEST(TuneChangesTest, IntegersAndBounds) {
  const auto s = Summary();
  std::string md = TuneChangeMarkdown({{"count", 9.0}, {"k1", 0.0}}, s);
  EXPECT_NE(Row(md, "count").find("| 100% | yes (high) |"), std::string::npos) << md;
  EXPECT_NE(Row(md, "k1").find("| 0% | yes (low) |"), std::string::npos) << md;
  md = TuneChangeMarkdown({{"count", 5.0}}, s);
  EXPECT_NE(Row(md, "count").find("| 50% | no |"), std::string::npos) << md;
  // Exactly 2% from an end is on the bound; just beyond is not.
  md = TuneChangeMarkdown({{"k1", 0.04}}, s);
  EXPECT_NE(Row(md, "k1").find("yes (low)"), std::string::npos) << md;
  md = TuneChangeMarkdown({{"k1", 0.05}}, s);
  EXPECT_NE(Row(md, "k1").find("| no |"), std::string::npos) << md;
}

TEST(TuneChangesTest, AParameterMissingFromTheSpaceHasItsValueAlone) {
  const std::string md = TuneChangeMarkdown({{"max_speed", 2.5}}, Summary());
  const std::string row = Row(md, "max_speed");
  ASSERT_FALSE(row.empty()) << md;
  EXPECT_NE(row.find("2.5"), std::string::npos) << row;
  EXPECT_EQ(row.find('%'), std::string::npos) << row;
  EXPECT_EQ(row.find("yes"), std::string::npos) << row;
  // No run.tune at all: the same.
  EXPECT_FALSE(
      Row(TuneChangeMarkdown({{"k1", 1.0}}, nlohmann::ordered_json::object()), "k1")
          .empty());
}

}  // namespace
}  // namespace pitchlab
