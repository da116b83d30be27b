// Replays for the tests of engine/replay.h (replay_test.cc, replay_jsonl_test.cc, and the
// re-simulation tests of experiments/run/replays/): one with every field exercised, a
// temporary file name per test, and the bytes an older writer made of a replay.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "base/crc32.h"
#include "base/rng.h"
#include "base/text_file.h"
#include "engine/replay.h"

namespace pitchlab::testing {

// A replay with every field exercised: random poses (headings unwrapped, beyond +-pi)
// and velocities (a few beyond what a file stores, so they saturate), every game state,
// calls with and without teams and fouls, labels in and out of range.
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
    const double fast = i % 17 == 9 ? 10.0 : 1.0;  // now and then beyond the range
    t.ball_vel = {rng.Uniform(-12.0, 12.0) * fast, rng.Uniform(-12.0, 12.0)};
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        t.robot_pos[team][k] = {rng.Uniform(-1.1, 1.1), rng.Uniform(-0.9, 0.9)};
        t.robot_heading[team][k] = rng.Uniform(-20.0, 20.0);
        t.robot_vel[team][k] = {rng.Uniform(-3.0, 3.0), rng.Uniform(-3.0, 3.0) * fast};
        t.robot_angular_vel[team][k] = rng.Uniform(-80.0, 80.0) * fast;
        t.roles[team][k] = static_cast<std::uint8_t>(i % 5 == 0 ? kNoLabel : (i + k) % 4);
      }
      t.mode[team] = static_cast<std::uint8_t>(i % 3 == 0 ? kNoLabel : i % 2);
    }
    r.ticks.push_back(t);
  }
  return r;
}

// The bytes a version 1, 2 or 3 writer made of `r`, rebuilt from a version 4 file:
// records cut to ReplayRecordBytes(version) (version 3: no velocities; 1 and 2: no
// rule, restart, flags or spot either), the header's version and record_bytes set,
// version 1 without the CRC-32. (tests/engine/replay_v3/ holds a file the version 3
// writer itself made.)
inline std::string OldVersionBytes(const Replay& r, std::uint32_t version,
                                   const std::string& temp_path) {
  WriteReplay(r, temp_path);
  const std::string v4 = ReadTextFile(temp_path, "replay");
  std::filesystem::remove(temp_path);
  auto u32_at = [&v4](std::size_t off) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(v4[off + i]);
    return v;
  };
  const std::size_t header_bytes = u32_at(12);
  nlohmann::json header = nlohmann::json::parse(v4.substr(16, header_bytes));
  const std::size_t record_bytes = ReplayRecordBytes(version);
  header["version"] = version;
  header["record_bytes"] = record_bytes;
  const std::string h = header.dump();
  auto put32 = [](std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
  };
  std::string out = v4.substr(0, 8);
  put32(out, version);
  put32(out, static_cast<std::uint32_t>(h.size()));
  out += h;
  const std::size_t records = 16 + header_bytes;
  for (std::size_t i = 0; i < r.ticks.size(); ++i) {
    out += v4.substr(records + i * kReplayRecordBytes, record_bytes);
  }
  out += v4.substr(records + r.ticks.size() * kReplayRecordBytes, 24);  // magic, K, hash
  if (version >= 2) put32(out, Crc32(out));
  return out;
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
