// A scenario's clock start (start_seconds, experiments/scripted/scenario_file.h) and a
// goal on the last tick of a half: the call list and the replay keep the clock's call
// after the goal, and the goal's recorded restart is the one that happens (engine/
// replay.h, TickRecord::clock_call).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/text_file.h"
#include "engine/replay_calls.h"
#include "experiments/scripted/scenario_run.h"

namespace pitchlab {
namespace {

const std::string kGoal =
    std::string(PITCHLAB_SOURCE_DIR) + "/experiments/scenarios/fira/goal.toml";

// fira/goal.toml (a ball rolled into the empty away goal) with `top` added at the top.
ScenarioOutcome Play(const std::string& top, const std::vector<std::string>& flags) {
  const std::string text = top + ReadTextFile(kGoal, "scenario file", 1 << 20);
  return RunScenario(ParseScenarioFile(text, kGoal, flags));
}

TEST(ScenarioClock, TheClockStartsWhereTheFileSays) {
  const ScenarioOutcome out = Play("start_seconds = 120.5\n", {});
  ASSERT_FALSE(out.replay.ticks.empty());
  EXPECT_EQ(out.replay.ticks.front().tick, 7231);  // 120.5 s at 60 Hz, then one tick
  EXPECT_EQ(out.replay.ticks.front().half, 0);
  std::string e;
  try {
    ParseScenarioFile("start_seconds = 300.0\n" + ReadTextFile(kGoal, "f", 1 << 20),
                      kGoal);
  } catch (const std::invalid_argument& ex) {
    e = ex.what();
  }
  EXPECT_NE(e.find("start_seconds"), std::string::npos) << e;
  EXPECT_NE(e.find("less than the half's 300 s"), std::string::npos) << e;
}

TEST(ScenarioClock, AGoalOnTheLastTickOfAHalfKeepsTheClocksCallAndRestart) {
  for (const char* profile : {"fira", "laws"}) {
    const std::vector<std::string> flags = {std::string("referee.profile=") + profile};
    // When does the goal come from the start? Then start that many ticks before the
    // half's end, so that it comes on the half's last tick.
    const std::vector<CallEntry> plain = CallsOf(Play("", flags).replay);
    ASSERT_EQ(plain.size(), 1u) << profile;
    ASSERT_EQ(plain[0].kind, CallKind::kGoal) << profile;
    EXPECT_EQ(plain[0].restart_team, kAway);  // the conceder kicks off, normally
    const std::int64_t ticks = plain[0].tick;
    for (const int half : {1, 2}) {
      const double start = (18000.0 - static_cast<double>(ticks)) / 60.0;
      const std::string top = "half = " + std::to_string(half) +
                              "\nstart_seconds = " + std::to_string(start) + "\n";
      const ScenarioOutcome out = Play(top, flags);
      const auto at = [&](std::int64_t tick) -> const TickRecord& {
        return out.replay.ticks.at(
            static_cast<std::size_t>(tick - out.replay.ticks.front().tick));
      };
      const std::vector<CallEntry> calls = CallsOf(out.replay);
      const std::int64_t end = 18000 * half;
      ASSERT_GE(calls.size(), 2u) << profile << " half " << half;
      EXPECT_EQ(calls[0].kind, CallKind::kGoal);
      EXPECT_EQ(calls[0].tick, end);
      EXPECT_EQ(calls[1].kind, half == 1 ? CallKind::kHalfTime : CallKind::kFullTime);
      EXPECT_EQ(calls[1].tick, end);
      EXPECT_EQ(calls[1].score_after, calls[0].score_after);
      EXPECT_TRUE(at(end).clock_call);
      if (half == 1) {
        // Half time: away kicks off the second half -- what the recorded restart says.
        EXPECT_EQ(calls[0].restart, RestartKind::kKickOff);
        EXPECT_EQ(calls[0].restart_team, kAway);
        const TickRecord& next = at(end + 1);
        EXPECT_EQ(next.half, 1);
        EXPECT_NEAR(next.ball.x, 0.0, 1e-9);  // the kick-off placement
        EXPECT_NEAR(next.ball.y, 0.0, 1e-9);
      } else {
        // Full time: no restart follows, and the match ends on that tick.
        EXPECT_EQ(calls[0].restart, RestartKind::kNone);
        EXPECT_EQ(out.replay.ticks.back().tick, end);
      }
    }
  }
}

}  // namespace
}  // namespace pitchlab
