// Match::NextView: a team driven from outside (the Python environment) looks at its
// view before it decides. Looking changes nothing: with camera noise and latency (whose
// noise comes from the match's RNG), a match whose views are fetched before every Step
// is the match played without, hash for hash; the view fetched is the one the team is
// then given; last_call reports the referee's calls, half and full time included.
#include <gtest/gtest.h>

#include "engine/match.h"
#include "tests/engine/test_teams.h"

namespace pitchlab {
namespace {

using testing::WobblyChaser;

MatchConfig NoisyConfig() {
  MatchConfig config;
  config.half_duration = 4.0;
  config.camera.position_noise = 0.003;
  config.camera.heading_noise = 0.02;
  config.camera.latency_ticks = 2;
  return config;
}

// Remembers the view it was given.
class Recorder : public WobblyChaser {
 public:
  TeamCommand Decide(const TeamView& v) override {
    last = v;
    return WobblyChaser::Decide(v);
  }
  TeamView last;
};

TEST(MatchNextView, LookingFirstChangesNothing) {
  WobblyChaser a1, b1;
  Match plain(NoisyConfig(), a1, b1, 77);
  const MatchResult want = plain.Run();

  Recorder a2, b2;
  Match looked(NoisyConfig(), a2, b2, 77);
  int calls = 0;
  while (!looked.Finished()) {
    const TeamView away = looked.NextView(kAway);  // away first: the order is the match's
    const TeamView home = looked.NextView(kHome);
    looked.Step();
    EXPECT_EQ(home.us[1].pos.x, a2.last.us[1].pos.x);
    EXPECT_EQ(away.ball.pos.y, b2.last.ball.pos.y);
    if (looked.last_call()) ++calls;
  }
  const MatchResult got = looked.Result();
  EXPECT_EQ(got.hash, want.hash);
  EXPECT_EQ(got.score, want.score);
  EXPECT_GE(calls, 2);  // half time and full time at least
  ASSERT_TRUE(looked.last_call().has_value());
  EXPECT_EQ(looked.last_call()->kind, CallKind::kFullTime);
}

}  // namespace
}  // namespace pitchlab
