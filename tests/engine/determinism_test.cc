// Determinism contract: the same config, seed and teams give the same match, tick for
// tick, in a run and in a re-simulation of its replay.
//   - A recorded match written to disk and read back carries the match's hash, and
//     re-simulating it from what the replay records (its header's seed and config_json,
//     read by MatchConfigFromJson) gives
//     every tick again, equal after quantisation, and the same hash: for each golden
//     scenario (tests/engine/scenarios.h), camera noise and latency included.
//   - The comparison can fail: a re-simulation from another seed, or with one wheel
//     command changed on one tick, is caught, at or after the changed tick, and the
//     failure names the first differing tick, the field and both values.
//   - Different seeds give different matches; camera noise is seeded from the match.
// The golden hashes themselves (per toolchain, as data) are tests/engine/golden_test.cc.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "engine/match_config_json.h"
#include "tests/engine/scenarios.h"
#include "tests/engine/test_teams.h"
#include "tests/engine/tick_diff.h"

namespace pitchlab {
namespace {

using testing::Hex;
using testing::PerturbedTeam;
using testing::PlayChasers;
using testing::Played;
using testing::PlayMatch;
using testing::SameTicks;
using testing::Scenario;
using testing::WobblyChaser;

MatchConfig TwoHalvesOf(double half_duration) {
  MatchConfig config;
  config.half_duration = half_duration;  // (s)
  return config;
}

MatchResult Play(std::uint64_t seed, const MatchConfig& config = TwoHalvesOf(20.0)) {
  return PlayChasers(config, seed, /*record=*/false).result;
}

// The MatchConfig a replay was played with, from what its header records: its
// config_json alone (the header's decision_hz and half_duration must agree with it).
MatchConfig ConfigFromReplay(const ReplayHeader& header) {
  const MatchConfig config = MatchConfigFromJson(header.config_json);
  if (config.decision_hz != header.decision_hz ||
      config.half_duration != header.half_duration) {
    throw std::invalid_argument("the replay header's timing disagrees with its config");
  }
  return config;
}

// Plays `replay` again from what it records (header seed and config) with `home` and
// `away`, which must be the kinds of team its header names; records the re-simulation.
Played ReSimulate(const Replay& replay, Team& home, Team& away) {
  const ReplayHeader& h = replay.header;
  if (home.Name() != h.home_name || away.Name() != h.away_name) {
    throw std::invalid_argument("the replay was played by " + h.home_name + " v " +
                                h.away_name + ", not " + home.Name() + " v " +
                                away.Name());
  }
  return PlayMatch(ConfigFromReplay(h), home, away, h.seed, /*record=*/true);
}

Played ReSimulateChasers(const Replay& replay) {
  WobblyChaser home, away;
  return ReSimulate(replay, home, away);
}

// Writes `replay` to a temporary file and reads it back.
Replay ThroughDisk(const Replay& replay) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) /
      ("pitchlab_" + name + "_" + std::to_string(::getpid()) + ".plr");
  WriteReplay(replay, path.string());
  Replay back = ReadReplay(path.string());
  std::filesystem::remove(path);
  return back;
}

TEST(Determinism, SameSeedSameHash) {
  const MatchResult a = Play(7), b = Play(7);
  EXPECT_EQ(Hex(a.hash), Hex(b.hash));
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.ticks, 2 * 20 * 60);
}

TEST(Determinism, DifferentSeedsDiffer) { EXPECT_NE(Play(7).hash, Play(8).hash); }

TEST(Determinism, CameraNoiseIsSeededFromTheMatch) {
  MatchConfig config = TwoHalvesOf(10.0);
  config.camera.position_noise = 0.002;  // (m)
  config.camera.latency_ticks = 2;
  const MatchResult a = Play(3, config), b = Play(3, config);
  EXPECT_EQ(Hex(a.hash), Hex(b.hash));
  EXPECT_NE(a.hash, Play(3, TwoHalvesOf(10.0)).hash);  // noise and latency do change it
}

// The comparison itself: the first differing record, its tick, the field, both values.
TEST(Determinism, FirstDifferenceNamesTheTickTheFieldAndBothValues) {
  const std::vector<TickRecord> a =
      Quantised(PlayChasers(TwoHalvesOf(1.0), 5, /*record=*/true).replay.ticks);
  ASSERT_EQ(a.size(), 120u);
  EXPECT_FALSE(FirstTickDifference(a, a));

  std::vector<TickRecord> b = a;
  b[40].robot_heading[kAway][3] += 0.5;  // (rad)
  b[41].ball.x += 0.1;                   // later differences are not the first
  const std::optional<TickDifference> d = FirstTickDifference(a, b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->index, 40u);
  EXPECT_EQ(d->tick, a[40].tick);
  EXPECT_EQ(d->field, "robot_heading[away][3]");
  EXPECT_NEAR(std::stod(d->second) - std::stod(d->first), 0.5, 1e-12);
  EXPECT_NE(Describe(*d).find("tick 41"), std::string::npos) << Describe(*d);
  EXPECT_FALSE(SameTicks(a, b));

  b = a;
  b[7].call = CallKind::kGoal;
  ASSERT_TRUE(FirstTickDifference(a, b));
  EXPECT_EQ(FirstTickDifference(a, b)->field, "call");
  EXPECT_EQ(FirstTickDifference(a, b)->second, CallKindName(CallKind::kGoal));

  b = a;
  b.pop_back();
  ASSERT_TRUE(FirstTickDifference(a, b));
  EXPECT_EQ(FirstTickDifference(a, b)->field, "tick count");
  EXPECT_EQ(FirstTickDifference(a, b)->index, 119u);
}

// Every golden scenario, recorded, written to disk, read back and re-simulated.
class ReSimulation : public ::testing::TestWithParam<Scenario> {};

TEST_P(ReSimulation, ReproducesEveryTickAndTheHashOfTheReplayOnDisk) {
  const Scenario& s = GetParam();
  const Played original = PlayChasers(s.config, s.seed, /*record=*/true);
  const Replay replay = ThroughDisk(original.replay);
  // The file carries the hash of the match it records, and all of its ticks.
  EXPECT_EQ(Hex(replay.match_hash), Hex(original.result.hash));
  ASSERT_EQ(static_cast<std::int64_t>(replay.ticks.size()), original.result.ticks);
  EXPECT_EQ(replay.header.seed, s.seed);

  const Played again = ReSimulateChasers(replay);
  EXPECT_EQ(Hex(again.result.hash), Hex(replay.match_hash));
  EXPECT_EQ(again.result.score, original.result.score);
  EXPECT_TRUE(SameTicks(replay.ticks, Quantised(again.replay.ticks)));
}

INSTANTIATE_TEST_SUITE_P(Determinism, ReSimulation,
                         ::testing::ValuesIn(testing::GoldenScenarios()),
                         [](const auto& info) { return info.param.name; });

TEST(Determinism, ReSimulationFromAnotherSeedIsCaught) {
  const MatchConfig config = TwoHalvesOf(5.0);
  Replay replay = ThroughDisk(PlayChasers(config, 11, /*record=*/true).replay);
  replay.header.seed = 12;
  const Played other = ReSimulateChasers(replay);
  EXPECT_NE(other.result.hash, replay.match_hash);
  const std::optional<TickDifference> d =
      FirstTickDifference(replay.ticks, Quantised(other.replay.ticks));
  ASSERT_TRUE(d) << "a different seed played the same match";
  RecordProperty("first_difference", Describe(*d));
}

TEST(Determinism, OneChangedWheelCommandIsCaughtAtItsTick) {
  const MatchConfig config = TwoHalvesOf(10.0);
  const Replay replay = ThroughDisk(PlayChasers(config, 11, /*record=*/true).replay);
  constexpr std::int64_t kTick = 300;  // decision tick of the change (5 s in)
  WobblyChaser home, away_inner;
  PerturbedTeam away(away_inner, kTick, /*robot=*/2);
  const Played other = ReSimulate(replay, home, away);
  EXPECT_NE(other.result.hash, replay.match_hash);
  const std::optional<TickDifference> d =
      FirstTickDifference(replay.ticks, Quantised(other.replay.ticks));
  ASSERT_TRUE(d) << "a full-speed wheel reversal at tick " << kTick << " changed nothing";
  // The decision at view tick N is applied in the step that the record of tick N + 1
  // describes, so nothing before can differ; and a wheel reversal at full speed moves
  // the robot by millimetres within a few ticks, far above the 0.05 mm quantisation,
  // so the difference found is the change's own.
  EXPECT_GE(d->tick, kTick + 1) << Describe(*d);
  EXPECT_LE(d->tick, kTick + 10) << Describe(*d);
  // The first field to differ may be another robot's, pushed in the same step (the
  // chasers play in a scrum), but the changed robot itself differs at that tick.
  EXPECT_NE(replay.ticks[d->index].robot_pos[kAway][2],
            QuantiseTick(other.replay.ticks[d->index]).robot_pos[kAway][2]);
  RecordProperty("first_difference", Describe(*d));
}

// The re-simulation plays the config the replay records, not one the test holds: a
// header whose config_json says slower robots plays another match, and a config_json
// the engine cannot read, or teams other than the header's, are refused.
TEST(Determinism, ReSimulationPlaysTheConfigItsReplayRecords) {
  const MatchConfig config = TwoHalvesOf(1.0);
  Replay replay = PlayChasers(config, 11, /*record=*/true).replay;
  MatchConfig slower = config;
  slower.robot.max_wheel_speed *= 0.5;
  Replay tampered = replay;
  tampered.header.config_json = MatchConfigJson(slower);
  EXPECT_NE(ReSimulateChasers(tampered).result.hash, replay.match_hash);
  EXPECT_EQ(ReSimulateChasers(replay).result.hash, replay.match_hash);
  tampered.header.config_json = R"({"robot":{"max_wheel_sped":1.0}})";
  EXPECT_THROW(ReSimulateChasers(tampered), std::invalid_argument);
  WobblyChaser home;
  testing::ScriptedTeam away;
  EXPECT_THROW(ReSimulate(replay, home, away), std::invalid_argument);
}

}  // namespace
}  // namespace pitchlab
