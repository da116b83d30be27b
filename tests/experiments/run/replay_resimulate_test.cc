// Re-simulating replays from their header alone (experiments/run/replays/replay_check.h):
// for every registered strategy (but simurosot, which needs a library) a recorded game
// against chaser, written to disk and read back, plays again identically tick by tick;
// a tampered replay is caught at the tick where it was changed (a velocity too); a file
// of an older version compares in the fields it holds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/replay_diff.h"
#include "experiments/run/job.h"
#include "experiments/run/play_game.h"
#include "experiments/run/replays/replay_check.h"
#include "strategies/core/registry.h"
#include "tests/engine/replay_test_util.h"

namespace pitchlab {
namespace {

// Short halves, and conditions off their defaults, so that the header's config_json
// (not the defaults) is what the re-simulation must follow.
MatchConfig ShortMatch() {
  MatchConfig c;
  c.field = FieldPreset("vsss");
  c.half_duration = 3.0;  // (s)
  c.camera.position_noise = 0.001;
  c.camera.latency_ticks = 1;
  c.referee.stalemate_time = 2.0;
  return c;
}

Replay Recorded(const std::string& home, const std::string& away, std::uint64_t seed) {
  Job job;
  job.home = MakeEntrant(home);
  job.away = MakeEntrant(away);
  job.match = std::make_shared<const MatchConfig>(ShortMatch());
  job.seed = seed;
  return *PlayGame(job, /*record_replay=*/true).replay;
}

// Writes `replay` to a temporary file and reads it back.
Replay ThroughDisk(const Replay& replay, const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) /
      ("pitchlab_resim_" + name + "_" + std::to_string(::getpid()) + ".pitchreplay");
  WriteReplay(replay, path.string());
  Replay back = ReadReplay(path.string());
  std::filesystem::remove(path);
  return back;
}

TEST(Resimulate, EveryStrategyReplaysIdenticallyFromItsHeader) {
  int checked = 0;
  for (const StrategyInfo* info : RegisteredStrategies()) {
    if (info->name == "simurosot" || info->name == "plugin") continue;  // need a library
    for (const bool at_home : {true, false}) {
      const std::string a = at_home ? info->name : "chaser";
      const std::string b = at_home ? "chaser" : info->name;
      const Replay replay = ThroughDisk(Recorded(a, b, 17), info->name);
      const Replay again = Resimulate(replay);
      EXPECT_EQ(again.header.home_name, a);
      EXPECT_EQ(again.ticks.size(), replay.ticks.size());
      const std::optional<std::string> d = FirstDifference(replay, again);
      EXPECT_FALSE(d) << a << " vs " << b << ": " << *d;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
}

TEST(Resimulate, AChangedBallPositionIsCaughtAtItsTick) {
  Replay replay = ThroughDisk(Recorded("principle", "chaser", 5), "ball");
  ASSERT_GT(replay.ticks.size(), 200u);
  TickRecord& t = replay.ticks[150];
  t.ball.x += 0.01;  // (m)
  const std::optional<std::string> d = FirstDifference(replay, Resimulate(replay));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rfind("tick " + std::to_string(t.tick) + ", ball.x: ", 0), 0u) << *d;
}

TEST(Resimulate, AChangedVelocityIsCaughtAtItsTick) {
  Replay replay = ThroughDisk(Recorded("principle", "chaser", 5), "vel");
  ASSERT_GT(replay.ticks.size(), 200u);
  TickRecord& t = replay.ticks[120];
  t.robot_vel[kAway][2].y += 0.002;  // (m/s) two units
  const std::optional<std::string> d = FirstDifference(replay, Resimulate(replay));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rfind("tick " + std::to_string(t.tick) + ", robot_vel[away][2].y: ", 0),
            0u)
      << *d;
  replay = ThroughDisk(Recorded("principle", "chaser", 5), "turn");
  replay.ticks[90].robot_angular_vel[kHome][1] += 0.01;  // (rad/s) one unit
  const std::optional<std::string> e = FirstDifference(replay, Resimulate(replay));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->rfind("tick " + std::to_string(replay.ticks[90].tick) +
                         ", robot_angular_vel[home][1]: ",
                     0),
            0u)
      << *e;
}

// A file of version 1 to 3 (the same match's bytes as that version's writer made them)
// plays again identically in the fields it holds (`pitchlab replay --verify` of an old
// file): its missing velocities (and for 1 and 2 the calls' rules) are no difference,
// and a change to what it holds still is.
TEST(Resimulate, AnOlderFileComparesInTheFieldsItsVersionHolds) {
  const Replay recorded = Recorded("principle", "chaser", 9);
  for (std::uint32_t version : {1u, 2u, 3u}) {
    SCOPED_TRACE("version " + std::to_string(version));
    Replay old = ParseReplay(
        testing::OldVersionBytes(recorded, version, testing::TempPath("old.plr")),
        "old.plr");
    ASSERT_EQ(old.version, version);
    const Replay again = Resimulate(old);
    const std::optional<std::string> d = FirstDifference(old, again);
    EXPECT_FALSE(d) << *d;
    const std::optional<std::string> r = FirstDifference(again, old);
    EXPECT_FALSE(r) << *r;
    old.ticks[100].robot_pos[kHome][3].x += 0.001;  // (m)
    const std::optional<std::string> e = FirstDifference(old, again);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->rfind("tick " + std::to_string(old.ticks[100].tick) +
                           ", robot_pos[home][3].x: ",
                       0),
              0u)
        << *e;
  }
}

TEST(Resimulate, AnotherSeedInTheHeaderIsCaughtWhereTheGamesPartWays) {
  const Replay original = ThroughDisk(Recorded("principle", "chaser", 5), "seed");
  Replay tampered = original;
  tampered.header.seed = 6;
  const std::optional<std::string> d = FirstDifference(tampered, Resimulate(tampered));
  ASSERT_TRUE(d) << "another seed played the same game";
  // Where the games of seeds 5 and 6 first differ, found independently.
  const std::optional<TickDifference> expected = FirstTickDifference(
      original.ticks, Quantised(Recorded("principle", "chaser", 6).ticks));
  ASSERT_TRUE(expected);
  EXPECT_EQ(
      d->rfind("tick " + std::to_string(expected->tick) + ", " + expected->field, 0), 0u)
      << *d << " vs " << Describe(*expected);
}

TEST(Resimulate, DifferencesInLengthAndHashAreNamed) {
  const Replay a = Recorded("chaser", "idle", 3);
  Replay b = a;
  b.ticks.pop_back();
  EXPECT_EQ(FirstDifference(a, b).value_or(""),
            "tick count: " + std::to_string(a.ticks.size()) + " vs " +
                std::to_string(b.ticks.size()));
  b = a;
  b.match_hash ^= 1;
  EXPECT_EQ(FirstDifference(a, b).value_or("").rfind("match hash: ", 0), 0u);
  EXPECT_FALSE(FirstDifference(a, a));
}

TEST(Resimulate, AHeaderItCannotRebuildIsAnError) {
  Replay r = Recorded("chaser", "idle", 3);
  r.header.home_name = "chasr";
  try {
    Resimulate(r);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("home team 'chasr'"), std::string::npos)
        << e.what();
  }
  r = Recorded("chaser", "idle", 3);
  r.header.config_json = "{\"camera\":{\"latency\":2}}";
  EXPECT_THROW(Resimulate(r), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
