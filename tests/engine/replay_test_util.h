// Replays for the tests of engine/replay.h (replay_test.cc, replay_jsonl_test.cc): one
// with every field exercised, and a temporary file name per test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "base/rng.h"
#include "engine/replay.h"

namespace pitchlab::testing {

// A replay with every field exercised: random poses (headings unwrapped, beyond +-pi),
// every game state, calls with and without teams and fouls, labels in and out of range.
inline Replay MakeReplay(int ticks, std::uint64_t seed = 7) {
  Replay r;
  r.header.home_name = "principle(k1=0.75)";
  r.header.away_name = "simurosot \"default\"";
  r.header.labels[kHome] = {{"defense", "attack"},
                            {"goalkeeper", "attacker", "supporter"}};
  r.header.labels[kAway] = {{}, {"keeper"}};
  r.header.field_name = "mirosot";
  r.header.field_length = 2.2;
  r.header.field_width = 1.8;
  r.header.decision_hz = 60.0;
  r.header.half_duration = 150.0;
  r.header.seed = 0xFEDCBA9876543210ull;  // above 2^63: must survive JSON
  r.header.config_json = R"({"substeps":2,"note":"quotes \" and \\ survive"})";
  r.match_hash = 0x0123456789ABCDEFull;
  Rng rng(seed);
  for (int i = 0; i < ticks; ++i) {
    TickRecord t;
    t.tick = i;
    t.time = i / 60.0;
    t.half = static_cast<std::uint8_t>(i >= ticks / 2);
    t.game_state = static_cast<GameState>(i % 6);
    t.score = {static_cast<std::uint8_t>(i / 10), static_cast<std::uint8_t>(i / 25)};
    if (i % 7 == 3) {
      t.call = CallKind::kFoul;
      t.call_team = static_cast<std::int8_t>(i % 2);
      t.foul = FoulKind::kGoalkeeperCharge;
      t.call_rule = CallRule::kGoalkeeperCharge;
      t.restart = RestartKind::kGoalKick;
      t.restart_team = static_cast<std::int8_t>(1 - i % 2);
    } else if (i % 11 == 5) {
      t.call = CallKind::kFreeBall;
      t.call_team = -1;
      t.call_rule = i % 2 == 0 ? CallRule::kStalemate : CallRule::kWallPin;
      t.restart = RestartKind::kFreeBall;
      t.restart_team = -1;
      t.spot = {rng.Uniform(-1.1, 1.1), rng.Uniform(-0.9, 0.9)};
    } else if (i % 13 == 6) {
      t.call = CallKind::kGoal;
      t.call_team = static_cast<std::int8_t>(i % 2);
      t.call_rule = CallRule::kGoal;
      t.restart = RestartKind::kKickOff;
      t.restart_team = static_cast<std::int8_t>(1 - i % 2);
      t.own_goal = i % 3 == 0;
    }
    t.ball = {rng.Uniform(-1.25, 1.25), rng.Uniform(-0.9, 0.9)};
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        t.robot_pos[team][k] = {rng.Uniform(-1.1, 1.1), rng.Uniform(-0.9, 0.9)};
        t.robot_heading[team][k] = rng.Uniform(-20.0, 20.0);
        t.roles[team][k] = static_cast<std::uint8_t>(i % 5 == 0 ? kNoLabel : (i + k) % 4);
      }
      t.mode[team] = static_cast<std::uint8_t>(i % 3 == 0 ? kNoLabel : i % 2);
    }
    r.ticks.push_back(t);
  }
  return r;
}

// A file name in the test temporary folder, distinct per test and per process.
inline std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::path(::testing::TempDir()) /
          ("pitchlab_" + std::string(info->name()) + "_" + std::to_string(::getpid()) +
           "_" + name))
      .string();
}

}  // namespace pitchlab::testing
