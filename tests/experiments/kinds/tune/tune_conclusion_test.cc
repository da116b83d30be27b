// The conclusion of a tuning report (experiments/kinds/tune/tune_report.h): it follows
// the validation's evidence, on scripted validation outcomes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/kinds/tune/tune_report.h"

namespace pitchlab {
namespace {

constexpr const char* kUse = "principle(params=out/best.toml)";
constexpr const char* kStart = "principle";

// A validation.json with the parts the conclusion reads: the weighted best - start
// difference (mean, interval, improved = its interval above 0) and the head to head.
nlohmann::ordered_json Validation(double mean, double lo, double hi, double elo,
                                  double elo_lo, double elo_hi) {
  nlohmann::ordered_json v;
  v["pairs"] = 40;
  v["weighted"]["difference"] = {{"metric", "goal_diff per game"},
                                 {"mean", mean},
                                 {"ci95", {lo, hi}},
                                 {"improved", lo > 0.0}};
  v["head_to_head"] = {
      {"opponent", "principle"}, {"elo", elo}, {"elo_ci95", {elo_lo, elo_hi}}};
  return v;
}

bool Has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(TuneConclusionTest, RecommendsTheTunedPointOnlyWhenValidationSaysItIsBetter) {
  const TuneConclusion c =
      ConcludeTuning(Validation(0.42, 0.10, 0.74, 35.0, 5.0, 65.0), kUse, kStart);
  EXPECT_EQ(c.verdict, "better");
  EXPECT_TRUE(Has(c.text, std::string("use: ") + kUse + "\n")) << c.text;
  EXPECT_TRUE(Has(c.text, "0.420 [0.100, 0.740]")) << c.text;
  EXPECT_FALSE(Has(c.text, "keep the start")) << c.text;
  EXPECT_TRUE(Has(c.markdown, std::string("use `") + kUse + "`")) << c.markdown;
}

TEST(TuneConclusionTest, NoImprovementKeepsTheStartPoint) {
  // The interval holds 0: not better, not worse.
  const TuneConclusion c =
      ConcludeTuning(Validation(0.05, -0.20, 0.30, 3.0, -20.0, 26.0), kUse, kStart);
  EXPECT_EQ(c.verdict, "no improvement");
  EXPECT_FALSE(Has(c.text, "use: ")) << c.text;
  EXPECT_TRUE(Has(c.text, "found no improvement")) << c.text;
  EXPECT_TRUE(Has(c.text, std::string("keep the start point: ") + kStart)) << c.text;
  EXPECT_TRUE(Has(c.text, "0.050 [-0.200, 0.300]")) << c.text;
  EXPECT_TRUE(Has(c.markdown, "keep the start point `principle`")) << c.markdown;
}

TEST(TuneConclusionTest, AWorseTunedPointIsCalledWorse) {
  // The difference's interval entirely below 0.
  TuneConclusion c =
      ConcludeTuning(Validation(-0.50, -0.80, -0.20, -30.0, -60.0, 1.0), kUse, kStart);
  EXPECT_EQ(c.verdict, "worse");
  EXPECT_FALSE(Has(c.text, "use: ")) << c.text;
  EXPECT_TRUE(Has(c.text, "worse than the start point")) << c.text;
  EXPECT_TRUE(Has(c.text, "keep the start point: principle")) << c.text;
  // The difference holds 0 but the head-to-head Elo interval is entirely below 0.
  c = ConcludeTuning(Validation(0.01, -0.10, 0.12, -45.0, -80.0, -10.0), kUse, kStart);
  EXPECT_EQ(c.verdict, "worse");
  EXPECT_FALSE(Has(c.text, "use: ")) << c.text;
  EXPECT_TRUE(Has(c.text, "loses to the strategy's defaults head to head")) << c.text;
  EXPECT_TRUE(Has(c.text, "-45.000 [-80.000, -10.000]")) << c.text;
  // Even an "improved" difference is not recommended against such a head to head.
  c = ConcludeTuning(Validation(0.30, 0.05, 0.55, -45.0, -80.0, -10.0), kUse, kStart);
  EXPECT_EQ(c.verdict, "worse");
  EXPECT_FALSE(Has(c.text, "use: ")) << c.text;
}

TEST(TuneConclusionTest, WithoutValidationNothingIsRecommended) {
  const TuneConclusion c = ConcludeTuning(nlohmann::ordered_json(), kUse, kStart);
  EXPECT_EQ(c.verdict, "not validated");
  EXPECT_FALSE(Has(c.text, "use: ")) << c.text;
  EXPECT_TRUE(Has(c.text, "validation_pairs = 0")) << c.text;
  EXPECT_TRUE(Has(c.text, kUse)) << c.text;
}

TEST(TuneConclusionTest, AnUnboundedHeadToHeadIntervalIsNotBelowZero) {
  // One end null (an infinite Elo bound, as JSON writes it): not "entirely below 0".
  nlohmann::ordered_json v = Validation(0.42, 0.10, 0.74, 35.0, 5.0, 65.0);
  v["head_to_head"]["elo_ci95"] = {nullptr, -5.0};
  EXPECT_EQ(ConcludeTuning(v, kUse, kStart).verdict, "worse");
  v["head_to_head"]["elo_ci95"] = {-5.0, nullptr};
  EXPECT_EQ(ConcludeTuning(v, kUse, kStart).verdict, "better");
}

}  // namespace
}  // namespace pitchlab
