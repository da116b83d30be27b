// Whole matches of the sample SimuroSot team
// (strategies/examples/sample_team/sample_team.c) through `simurosot(lib=...)`: finite
// commands, reproducibility (also with two teams of one library and matches on two
// threads), the change of ends. The library comes from PITCHLAB_SAMPLE_TEAM_SO; the tests
// skip when it is not set.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <thread>

#include "engine/match.h"
#include "strategies/core/audited_team.h"
#include "strategies/core/registry.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

MatchConfig ShortMatch() {
  MatchConfig config;
  config.half_duration = 15.0;
  return config;
}

MatchResult PlayMatch(const std::string& home, const std::string& away,
                      std::uint64_t seed, long* bad = nullptr, long* moving = nullptr) {
  AuditedTeam h(MakeStrategy(home));
  AuditedTeam a(MakeStrategy(away));
  Match match(ShortMatch(), h, a, seed);
  const MatchResult result = match.Run();
  if (bad != nullptr) *bad = h.violations() + a.violations();
  if (moving != nullptr) *moving = h.moving_robot_ticks();
  return result;
}

TEST(SimuroSotMatchTest, TheSampleTeamPlaysAWholeSeededMatch) {
  const std::string sample = testing::SampleTeamLibrary();
  if (sample.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  const std::string spec = "simurosot(lib=\"" + sample + "\")";
  long bad = -1, moving = 0;
  const MatchResult r = PlayMatch(spec, "idle", 11, &bad, &moving);
  EXPECT_EQ(bad, 0);
  EXPECT_GT(moving, 0);
  EXPECT_EQ(r.ticks, static_cast<std::int64_t>(2 * 15.0 * 60.0));
  // Against a team that stands still, four chasers score.
  EXPECT_GT(r.score[kHome], 0);
  EXPECT_EQ(r.score[kAway], 0);
  // Same seed, same match.
  EXPECT_EQ(PlayMatch(spec, "idle", 11).hash, r.hash);
}

TEST(SimuroSotMatchTest, TheSampleTeamFollowsTheChangeOfEndsWithSideHome) {
  const std::string sample = testing::SampleTeamLibrary();
  if (sample.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  // side=home: the library sees the real world, so its own goal changes ends at half
  // time; the sample notices at the second half's kick-off and attacks the other end.
  // Its chasers crowd the idle goalkeeper's goal area, so its goals are mostly
  // disallowed: a goal or a disallowed goal for home means it attacked the right end,
  // and so does the ball spending the half in the idle team's half.
  AuditedTeam home(MakeStrategy("simurosot(lib=\"" + sample + "\",side=home)"));
  AuditedTeam away(MakeStrategy("idle"));
  Match match(ShortMatch(), home, away, 21);
  int home_scores = 0;  // goals and disallowed goals in the first half
  int away_goals = 0;
  std::array<double, 2> ball_x_sum{0.0, 0.0};  // (m), per half
  std::array<int, 2> ticks{0, 0};
  while (match.Step()) {
    const int half = match.world().half == 0 ? 0 : 1;
    ball_x_sum[half] += match.world().ball.pos.x;
    ++ticks[half];
    const std::optional<Call>& call = match.last_call();
    if (!call) continue;
    const bool scored =
        call->kind == CallKind::kGoal || call->kind == CallKind::kDisallowedGoal;
    if (scored && call->team == kHome && half == 0) ++home_scores;
    if (scored && call->team == kAway) ++away_goals;
  }
  EXPECT_GT(home_scores, 0);
  // Home attacks +x in the first half and -x in the second (AttackSign).
  EXPECT_GT(ball_x_sum[0] / ticks[0], 0.3);
  EXPECT_LT(ball_x_sum[1] / ticks[1], -0.3);
  EXPECT_EQ(away_goals, 0);  // no own goals after the change of ends
  EXPECT_EQ(home.violations(), 0) << home.first_violation();
}

TEST(SimuroSotMatchTest, TwoTeamsFromOneLibraryOnSeveralThreadsStayReproducible) {
  const std::string sample = testing::SampleTeamLibrary();
  if (sample.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  const std::string spec = "simurosot(lib=\"" + sample + "\")";
  // The sample keeps its state in userData only, so it is reproducible even when two
  // teams of one match and two matches at once use the same copy.
  const std::uint64_t alone = PlayMatch(spec, spec, 5).hash;
  std::uint64_t h1 = 0, h2 = 0;
  long bad1 = -1, bad2 = -1;
  std::thread t1([&] { h1 = PlayMatch(spec, spec, 5, &bad1).hash; });
  std::thread t2([&] { h2 = PlayMatch(spec, spec, 5, &bad2).hash; });
  t1.join();
  t2.join();
  EXPECT_EQ(h1, alone);
  EXPECT_EQ(h2, alone);
  EXPECT_EQ(bad1, 0);
  EXPECT_EQ(bad2, 0);
}

TEST(SimuroSotMatchTest, TheSampleTeamAgainstTheDefaultTeam) {
  const std::string sample = testing::SampleTeamLibrary();
  if (sample.empty()) GTEST_SKIP() << testing::kNoSampleMessage;
  long bad = -1;
  const MatchResult r = PlayMatch("simurosot(lib=\"" + sample + "\",side=right)",
                                  "simurosot_default", 3, &bad);
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(r.ticks, static_cast<std::int64_t>(2 * 15.0 * 60.0));
}

}  // namespace
}  // namespace pitchlab
