// Replays (engine/replay.h): binary round trip (velocities of a real match too), the
// documented byte layout, errors for damaged files, quantisation bounds and saturation,
// older versions (and a file the version 3 writer made), building a record from the
// world and the game state names. The JSON-lines export is in replay_jsonl_test.cc.
#include "engine/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "base/crc32.h"
#include "engine/replay_codec.h"
#include "tests/engine/replay_test_util.h"
#include "tests/engine/scenarios.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::MakeReplay;
using testing::OldVersionBytes;
using testing::TempPath;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t U32At(const std::string& b, std::size_t off) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[off + i]);
  return v;
}

// The error ReadReplay gives for `bytes`; "" when it reads them.
std::string ReadError(const std::string& path, const std::string& bytes) {
  WriteBytes(path, bytes);
  try {
    ReadReplay(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

void ExpectHeadersEqual(const ReplayHeader& a, const ReplayHeader& b) {
  EXPECT_EQ(a.home_name, b.home_name);
  EXPECT_EQ(a.away_name, b.away_name);
  for (int t = 0; t < kTeams; ++t) {
    EXPECT_EQ(a.labels[t].modes, b.labels[t].modes);
    EXPECT_EQ(a.labels[t].roles, b.labels[t].roles);
  }
  EXPECT_EQ(a.field_name, b.field_name);
  EXPECT_EQ(a.field_length, b.field_length);
  EXPECT_EQ(a.field_width, b.field_width);
  EXPECT_EQ(a.decision_hz, b.decision_hz);
  EXPECT_EQ(a.half_duration, b.half_duration);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.config_json, b.config_json);
}

TEST(Replay, RoundTripGivesTheQuantisedRecordsHeaderAndHash) {
  const Replay original = MakeReplay(200);
  const std::string path = TempPath("round_trip.plr");
  WriteReplay(original, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const Replay back = ReadReplay(path);
  ExpectHeadersEqual(back.header, original.header);
  EXPECT_EQ(back.match_hash, original.match_hash);
  ASSERT_EQ(back.ticks.size(), original.ticks.size());
  for (std::size_t i = 0; i < back.ticks.size(); ++i) {
    EXPECT_TRUE(back.ticks[i] == QuantiseTick(original.ticks[i])) << "tick " << i;
  }
  // Writing what was read gives the same file, byte for byte.
  const std::string again = TempPath("again.plr");
  WriteReplay(back, again);
  EXPECT_EQ(ReadBytes(again), ReadBytes(path));
  fs::remove(path);
  fs::remove(again);
}

TEST(Replay, FileFollowsTheDocumentedLittleEndianLayout) {
  Replay r = MakeReplay(3);
  r.ticks[0].tick = 0x0102030405060708ll;
  r.ticks[0].ball = {0.12345, -0.0001};          // 1235 and -1 units of 0.1 mm
  r.ticks[0].robot_heading[kHome][0] = kPi / 2;  // a quarter turn: 16384 units
  r.ticks[0].call = CallKind::kFreeBall;
  r.ticks[0].call_rule = CallRule::kWallPin;
  r.ticks[0].restart = RestartKind::kFreeBall;
  r.ticks[0].restart_team = -1;
  r.ticks[0].own_goal = true;  // not a goal's, but stored all the same
  r.ticks[0].spot = {-0.5, 0.0002};
  r.ticks[0].ball_vel = {1.2345, -40.0};  // 1235 mm/s; saturates at -32767
  r.ticks[0].robot_vel[kHome][0] = {-0.0004, 2.9};
  r.ticks[0].robot_angular_vel[kHome][0] = -70.0;  // -7000 units of 0.01 rad/s
  r.ticks[0].robot_vel[kAway][4] = {0.001, 0.0};
  r.ticks[0].robot_angular_vel[kAway][4] = 1e6;  // saturates at 32767
  const std::string path = TempPath("layout.plr");
  WriteReplay(r, path);
  const std::string b = ReadBytes(path);
  fs::remove(path);
  ASSERT_GE(b.size(), 16u);
  EXPECT_EQ(b.substr(0, 8), "PLREPLAY");
  EXPECT_EQ(U32At(b, 8), kReplayVersion);
  const std::size_t header_bytes = U32At(b, 12);
  const auto header = nlohmann::json::parse(b.substr(16, header_bytes));
  EXPECT_EQ(header.at("record_bytes").get<std::size_t>(), kReplayRecordBytes);
  EXPECT_EQ(header.at("seed").get<std::uint64_t>(), r.header.seed);
  const std::size_t rec = 16 + header_bytes;
  ASSERT_EQ(b.size(), rec + 3 * kReplayRecordBytes + 28);
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 0]), 0x08);  // i64 tick, low byte first
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 7]), 0x01);
  EXPECT_EQ(U32At(b, rec + 35), 1235u);
  EXPECT_EQ(U32At(b, rec + 39), 0xFFFFFFFFu);                // -1 as i32
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 51]), 0x00);  // home robot 0 heading
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 52]), 0x40);  // 0x4000
  // Version 3's fields after the bodies.
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 143]),
            static_cast<int>(CallRule::kWallPin));
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 144]),
            static_cast<int>(RestartKind::kFreeBall));
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 145]), 0xFF);  // -1 as i8
  EXPECT_EQ(static_cast<unsigned char>(b[rec + 146]), 0x01);  // own-goal flag
  EXPECT_EQ(U32At(b, rec + 147), static_cast<std::uint32_t>(-5000));
  EXPECT_EQ(U32At(b, rec + 151), 2u);
  // Version 4's velocities after them, i16 each.
  auto i16_at = [&b](std::size_t off) {
    return static_cast<std::int16_t>(static_cast<unsigned char>(b[off]) |
                                     (static_cast<unsigned char>(b[off + 1]) << 8));
  };
  EXPECT_EQ(i16_at(rec + 155), 1235);
  EXPECT_EQ(i16_at(rec + 157), -32767);
  EXPECT_EQ(i16_at(rec + 159), 0);  // home robot 0: -0.4 mm/s rounds to 0
  EXPECT_EQ(i16_at(rec + 161), 2900);
  EXPECT_EQ(i16_at(rec + 163), -7000);
  EXPECT_EQ(i16_at(rec + 159 + 9 * 6), 1);  // away robot 4 (the last body)
  EXPECT_EQ(i16_at(rec + 159 + 9 * 6 + 2), 0);
  EXPECT_EQ(i16_at(rec + 159 + 9 * 6 + 4), 32767);
  EXPECT_EQ(kReplayRecordBytes, 219u);
  EXPECT_EQ(159u + 10 * 6, kReplayRecordBytes);
  const std::size_t trailer = rec + 3 * kReplayRecordBytes;
  EXPECT_EQ(b.substr(trailer, 8), "PLREPEND");
  EXPECT_EQ(U32At(b, trailer + 8), 3u);
  EXPECT_EQ(U32At(b, trailer + 16), 0x89ABCDEFu);  // low half of the hash
  // The CRC-32 of every byte before it closes the file.
  EXPECT_EQ(U32At(b, trailer + 24), Crc32(std::string_view(b).substr(0, trailer + 24)));
}

TEST(Replay, QuantisationErrorIsWithinTheStatedBounds) {
  const Replay r = MakeReplay(300, 99);
  const double pos_bound = 0.5e-4 + 1e-12;           // half of 0.1 mm
  const double heading_bound = kPi / 65536 + 1e-12;  // half of 2^-16 turn
  const double vel_bound = 0.5e-3 + 1e-12;           // half of 1 mm/s
  const double turn_bound = 0.5e-2 + 1e-12;          // half of 0.01 rad/s
  double worst_pos = 0.0, worst_heading = 0.0, worst_vel = 0.0, worst_turn = 0.0;
  int saturated = 0;
  // The error of a velocity or turn rate: against the value clamped to the stored range.
  auto rate_error = [&saturated](double stored, double v, double limit) {
    if (std::abs(v) > limit) {
      ++saturated;
      EXPECT_EQ(stored, std::copysign(limit, v));
    }
    return std::abs(stored - std::clamp(v, -limit, limit));
  };
  for (const TickRecord& t : r.ticks) {
    const TickRecord q = QuantiseTick(t);
    EXPECT_TRUE(QuantiseTick(q) == q);  // idempotent
    EXPECT_EQ(q.time, t.time);          // stored exactly
    worst_pos = std::max(
        {worst_pos, std::abs(q.ball.x - t.ball.x), std::abs(q.ball.y - t.ball.y)});
    worst_vel = std::max({worst_vel, rate_error(q.ball_vel.x, t.ball_vel.x, 32.767),
                          rate_error(q.ball_vel.y, t.ball_vel.y, 32.767)});
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        worst_vel = std::max(
            {worst_vel,
             rate_error(q.robot_vel[team][k].x, t.robot_vel[team][k].x, 32.767),
             rate_error(q.robot_vel[team][k].y, t.robot_vel[team][k].y, 32.767)});
        worst_turn =
            std::max(worst_turn, rate_error(q.robot_angular_vel[team][k],
                                            t.robot_angular_vel[team][k], 327.67));
        worst_pos = std::max({worst_pos,
                              std::abs(q.robot_pos[team][k].x - t.robot_pos[team][k].x),
                              std::abs(q.robot_pos[team][k].y - t.robot_pos[team][k].y)});
        const double h = q.robot_heading[team][k];
        EXPECT_GE(h, -kPi);
        EXPECT_LT(h, kPi);
        worst_heading =
            std::max(worst_heading, std::abs(WrapAngle(h - t.robot_heading[team][k])));
      }
    }
  }
  EXPECT_LE(worst_pos, pos_bound);
  EXPECT_LE(worst_heading, heading_bound);
  EXPECT_LE(worst_vel, vel_bound);
  EXPECT_LE(worst_turn, turn_bound);
  EXPECT_GT(saturated, 10);  // MakeReplay's fast ticks went beyond the range
  // Random values use most of the quantum: the bounds are not loose.
  EXPECT_GT(worst_pos, 0.9 * 0.5e-4);
  EXPECT_GT(worst_heading, 0.9 * kPi / 65536);
  EXPECT_GT(worst_vel, 0.9 * 0.5e-3);
  EXPECT_GT(worst_turn, 0.9 * 0.5e-2);
}

TEST(Replay, VelocitiesSaturateAtTheStoredRangeAndNonFiniteOnesAreRejected) {
  TickRecord t;
  t.ball_vel = {32.7674, -1e300};
  t.robot_vel[kHome][2] = {50.0, -32.768};
  t.robot_angular_vel[kAway][1] = -400.0;
  t.robot_angular_vel[kAway][2] = 327.674;
  const TickRecord q = QuantiseTick(t);
  EXPECT_EQ(q.ball_vel.x, 32.767);
  EXPECT_EQ(q.ball_vel.y, -32.767);
  EXPECT_EQ(q.robot_vel[kHome][2].x, 32.767);
  EXPECT_EQ(q.robot_vel[kHome][2].y, -32.767);
  EXPECT_EQ(q.robot_angular_vel[kAway][1], -327.67);
  EXPECT_EQ(q.robot_angular_vel[kAway][2], 327.67);
  EXPECT_TRUE(QuantiseTick(q) == q);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    TickRecord n;
    n.tick = 8;
    n.robot_vel[kAway][3].y = bad;
    try {
      QuantiseTick(n);
      ADD_FAILURE() << "expected std::invalid_argument for " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(Contains(e.what(), "tick 8") &&
                  Contains(e.what(), "robot_vel[1][3].y") &&
                  Contains(e.what(), "allowed: a finite number (beyond +-32.767 m/s"))
          << e.what();
    }
    n = TickRecord{};
    n.robot_angular_vel[kHome][0] = bad;
    EXPECT_THROW(QuantiseTick(n), std::invalid_argument);
  }
}

// A real match: the velocities a replay stores are the world's (m/s and rad/s, world
// frame) within the quantum, and they agree with how the stored positions move.
TEST(Replay, AMatchsVelocitiesRoundTripAndAgreeWithItsPositions) {
  MatchConfig config;
  config.half_duration = 10.0;  // (s)
  const testing::Played played = testing::PlayChasers(config, 11, /*record=*/true);
  const Replay& raw = played.replay;
  ASSERT_EQ(raw.ticks.size(), 1200u);
  const std::string path = TempPath("match.plr");
  WriteReplay(raw, path);
  const Replay back = ReadReplay(path);
  fs::remove(path);
  ASSERT_TRUE(back.HasVelocities());
  ASSERT_EQ(back.ticks.size(), raw.ticks.size());
  double worst_vel = 0.0, worst_turn = 0.0, top_robot = 0.0, top_ball = 0.0,
         top_turn = 0.0;
  for (std::size_t i = 0; i < back.ticks.size(); ++i) {
    const TickRecord &a = raw.ticks[i], &b = back.ticks[i];
    worst_vel = std::max({worst_vel, std::abs(b.ball_vel.x - a.ball_vel.x),
                          std::abs(b.ball_vel.y - a.ball_vel.y)});
    top_ball = std::max(top_ball, a.ball_vel.Norm());
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        worst_vel = std::max({worst_vel,
                              std::abs(b.robot_vel[team][k].x - a.robot_vel[team][k].x),
                              std::abs(b.robot_vel[team][k].y - a.robot_vel[team][k].y)});
        worst_turn = std::max(worst_turn, std::abs(b.robot_angular_vel[team][k] -
                                                   a.robot_angular_vel[team][k]));
        top_robot = std::max(top_robot, a.robot_vel[team][k].Norm());
        top_turn = std::max(top_turn, std::abs(a.robot_angular_vel[team][k]));
      }
    }
  }
  EXPECT_LE(worst_vel, 0.5e-3 + 1e-12);
  EXPECT_LE(worst_turn, 0.5e-2 + 1e-12);
  // The robots and the ball did move: the velocities are not all zero.
  EXPECT_GT(top_robot, 0.5);
  EXPECT_GT(top_ball, 0.2);
  EXPECT_GT(top_turn, 1.0);
  // Between two ticks of play a robot's displacement over the tick is about the mean of
  // its two stored velocities (world frame, m/s); restarts (which place the robots) are
  // left out.
  const double hz = raw.header.decision_hz;
  double sum_error = 0.0, sum_speed = 0.0;
  for (std::size_t i = 1; i < back.ticks.size(); ++i) {
    const TickRecord &p = back.ticks[i - 1], &t = back.ticks[i];
    if (p.call != CallKind::kNone || p.game_state != GameState::kPlay ||
        t.game_state != GameState::kPlay) {
      continue;
    }
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        const Vec2 moved = (t.robot_pos[team][k] - p.robot_pos[team][k]) * hz;
        const Vec2 mean = (t.robot_vel[team][k] + p.robot_vel[team][k]) * 0.5;
        sum_error += (moved - mean).Norm();
        sum_speed += mean.Norm();
      }
    }
  }
  std::cout << "mean |displacement * hz - mean velocity| / mean speed: "
            << sum_error / sum_speed << "\n";
  EXPECT_LT(sum_error, 0.1 * sum_speed);
}

TEST(Replay, UnstorableValuesAreRejected) {
  Replay r = MakeReplay(5);
  r.ticks[2].ball.x = std::numeric_limits<double>::quiet_NaN();
  const std::string path = TempPath("nan.plr");
  try {
    WriteReplay(r, path);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "tick 2")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "ball.x")) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  TickRecord t;
  t.robot_heading[kAway][3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(QuantiseTick(t), std::invalid_argument);
  // An enum field the reader would reject is refused at write time too.
  r = MakeReplay(5);
  r.ticks[4].call_team = 5;
  try {
    WriteReplay(r, path);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "tick 4") && Contains(e.what(), "call_team"))
        << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(Replay, DamagedFilesGiveErrorsThatNameTheFile) {
  const std::string good_path = TempPath("good.plr");
  WriteReplay(MakeReplay(10), good_path);
  const std::string good = ReadBytes(good_path);
  fs::remove(good_path);
  const std::string path = TempPath("damaged.plr");
  const std::size_t header_bytes = U32At(good, 12);
  const std::size_t records = 16 + header_bytes;

  std::string bad = good;
  bad[0] = 'X';
  std::string e = ReadError(path, bad);
  EXPECT_TRUE(Contains(e, path)) << e;
  EXPECT_TRUE(Contains(e, "bad magic")) << e;

  bad = good;
  bad[8] = 5;
  e = ReadError(path, bad);
  EXPECT_TRUE(Contains(e, path) && Contains(e, "unsupported version 5")) << e;
  EXPECT_TRUE(Contains(e, "reads versions 1 to 4")) << e;

  e = ReadError(path, good.substr(0, 16 + header_bytes / 2));
  EXPECT_TRUE(Contains(e, path) && Contains(e, "truncated header")) << e;

  // Cut inside record 9 (the last one): its bytes and the trailer are missing.
  e = ReadError(path, good.substr(0, records + 9 * kReplayRecordBytes + 50));
  EXPECT_TRUE(Contains(e, path) && Contains(e, "truncated record 9")) << e;

  e = ReadError(path, good.substr(0, records + 10 * kReplayRecordBytes));
  EXPECT_TRUE(Contains(e, path) && Contains(e, "missing trailer after 10 records")) << e;

  e = ReadError(path, good.substr(0, good.size() - 5));
  EXPECT_TRUE(Contains(e, path) && Contains(e, "truncated trailer")) << e;

  // A whole record lost from the middle: the trailer's count disagrees.
  bad = good;
  bad.erase(records + 4 * kReplayRecordBytes, kReplayRecordBytes);
  e = ReadError(path, bad);
  EXPECT_TRUE(Contains(e, path) && Contains(e, "declares 10 ticks")) << e;

  // A changed byte (game_state of record 3) fails the checksum before it is read.
  bad = good;
  bad[records + 3 * kReplayRecordBytes + 17] = 9;
  e = ReadError(path, bad);
  EXPECT_TRUE(Contains(e, path) && Contains(e, "bad checksum")) << e;
  // With a checksum that matches the change, the range check still names the field.
  bad.resize(bad.size() - 4);
  const std::uint32_t crc = Crc32(bad);
  for (int k = 0; k < 4; ++k) bad.push_back(static_cast<char>((crc >> (8 * k)) & 0xFF));
  e = ReadError(path, bad);
  EXPECT_TRUE(Contains(e, "record 3") && Contains(e, "game_state")) << e;

  EXPECT_EQ(ReadError(path, good), "");  // the undamaged bytes read fine
  fs::remove(path);

  try {
    ReadReplay(path + ".missing");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& err) {
    EXPECT_TRUE(Contains(err.what(), path + ".missing")) << err.what();
  }
}

TEST(Replay, Versions1To3StillReadWithTheNewFieldsAtTheirDefaults) {
  const Replay original = MakeReplay(60);
  for (std::uint32_t version : {1u, 2u, 3u}) {
    const Replay back =
        ParseReplay(OldVersionBytes(original, version, TempPath("old.plr")), "old.plr");
    EXPECT_EQ(back.version, version);
    EXPECT_FALSE(back.HasVelocities());
    ExpectHeadersEqual(back.header, original.header);
    EXPECT_EQ(back.match_hash, original.match_hash);
    ASSERT_EQ(back.ticks.size(), original.ticks.size());
    for (std::size_t i = 0; i < back.ticks.size(); ++i) {
      TickRecord expected = QuantiseTick(original.ticks[i]);
      if (version < 3) {
        expected.call_rule = CallRule::kNone;
        expected.restart = RestartKind::kNone;
        expected.restart_team = -1;
        expected.own_goal = false;
        expected.spot = {};
      }
      expected.ball_vel = {};
      expected.robot_vel = {};
      expected.robot_angular_vel = {};
      EXPECT_TRUE(back.ticks[i] == expected) << "version " << version << " tick " << i;
      // StoredAs says the same.
      EXPECT_TRUE(StoredAs(original.ticks[i], version) == expected) << i;
    }
  }
  EXPECT_TRUE(StoredAs(original.ticks[5], 4) == QuantiseTick(original.ticks[5]));
  // A version 2 header that claims version 3's record size is refused.
  std::string bad = OldVersionBytes(original, 2, TempPath("old.plr"));
  const std::size_t at = bad.find("\"record_bytes\":143");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 18, "\"record_bytes\":155");
  bad.resize(bad.size() - 4);
  const std::uint32_t crc = Crc32(bad);
  for (int k = 0; k < 4; ++k) bad.push_back(static_cast<char>((crc >> (8 * k)) & 0xFF));
  try {
    ParseReplay(bad, "old.plr");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "records of version 2 are 143 bytes")) << e.what();
  }
}

// tests/engine/replay_v3/match.pitchreplay: 0.6 s of principle vs chaser, written by
// the version 3 writer (commit 5f03d0d, `pitchlab match --home principle --away chaser
// --minutes 0.01 --replay ...`), and match.jsonl, what that build's `pitchlab replay
// --jsonl` made of it.
TEST(Replay, AFileTheVersion3WriterMadeStillReadsAndExportsAsItDid) {
  const std::string dir = std::string(PITCHLAB_SOURCE_DIR) + "/tests/engine/replay_v3/";
  const Replay r = ReadReplay(dir + "match.pitchreplay");
  EXPECT_EQ(r.version, 3u);
  EXPECT_FALSE(r.HasVelocities());
  EXPECT_EQ(r.header.home_name, "principle");
  ASSERT_EQ(r.ticks.size(), 36u);
  int calls = 0;
  double moved = 0.0;
  for (const TickRecord& t : r.ticks) {
    EXPECT_EQ(t.ball_vel, Vec2{});
    for (int team = 0; team < kTeams; ++team) {
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        EXPECT_EQ(t.robot_vel[team][k], Vec2{});
        EXPECT_EQ(t.robot_angular_vel[team][k], 0.0);
        moved += (t.robot_pos[team][k] - r.ticks[0].robot_pos[team][k]).Norm();
      }
    }
    if (t.call != CallKind::kNone) {
      ++calls;
      EXPECT_NE(t.call_rule, CallRule::kNone);  // version 3 holds the rule
    }
  }
  EXPECT_EQ(calls, 2);  // half time and full time
  EXPECT_GT(moved, 0.0);
  std::ostringstream out;
  ExportReplayJsonl(r, out);
  EXPECT_EQ(out.str(), ReadTextFile(dir + "match.jsonl", "jsonl"));
}

TEST(Replay, AStoredRateOfMinus32768IsRefused) {
  const std::string path = TempPath("rate.plr");
  WriteReplay(MakeReplay(4), path);
  std::string b = ReadBytes(path);
  fs::remove(path);
  const std::size_t rec = 16 + U32At(b, 12);
  // Record 2, home robot 1's turn rate (never written: the writer clamps to 32767).
  const std::size_t at = rec + 2 * kReplayRecordBytes + 159 + 1 * 6 + 4;
  b[at] = 0x00;
  b[at + 1] = static_cast<char>(0x80);
  b.resize(b.size() - 4);
  const std::uint32_t crc = Crc32(b);
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>((crc >> (8 * k)) & 0xFF));
  const std::string e = ReadError(path, b);
  fs::remove(path);
  EXPECT_TRUE(Contains(e, path) && Contains(e, "record 2") &&
              Contains(e, "robot_angular_vel") && Contains(e, "-32767..32767"))
      << e;
}

TEST(Replay, CallRuleRestartOwnGoalAndSpotRoundTrip) {
  const Replay original = MakeReplay(80);
  const std::string path = TempPath("calls.plr");
  WriteReplay(original, path);
  const Replay back = ReadReplay(path);
  fs::remove(path);
  int free_balls = 0, own_goals = 0;
  for (std::size_t i = 0; i < back.ticks.size(); ++i) {
    const TickRecord& t = back.ticks[i];
    const TickRecord q = QuantiseTick(original.ticks[i]);
    EXPECT_EQ(t.call_rule, q.call_rule) << i;
    EXPECT_EQ(t.restart, q.restart) << i;
    EXPECT_EQ(t.restart_team, q.restart_team) << i;
    EXPECT_EQ(t.own_goal, q.own_goal) << i;
    EXPECT_EQ(t.spot, q.spot) << i;
    free_balls += t.call == CallKind::kFreeBall ? 1 : 0;
    own_goals += t.own_goal ? 1 : 0;
  }
  EXPECT_GT(free_balls, 0);
  EXPECT_GT(own_goals, 0);
  // A rule outside the enum cannot be written.
  Replay bad = original;
  bad.ticks[3].call_rule = static_cast<CallRule>(200);
  EXPECT_THROW(WriteReplay(bad, path), std::invalid_argument);
}

TEST(Replay, WriteToAMissingDirectoryFailsNamingTheFile) {
  const std::string path = TempPath("no_such_dir") + "/replay.plr";
  try {
    WriteReplay(MakeReplay(2), path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), path)) << e.what();
  }
}

TEST(Replay, MakeTickRecordCopiesTheWorldCommandsAndCall) {
  WorldState w;
  w.tick = 1234;
  w.time = 1234 / 60.0;
  w.half = 1;
  w.game_state = GameState::kPenaltyKick;
  w.score = {3, 300};
  w.ball.pos = {0.3, -0.2};
  w.robots[kAway][4].pos = {-0.7, 0.1};
  w.robots[kAway][4].heading = 2.5;
  w.robots[kAway][4].vel = {1.5, -0.25};
  w.robots[kAway][4].angular_vel = -12.5;
  w.robots[kHome][1].vel = {-2.0, 0.5};
  w.ball.vel = {4.0, -3.0};
  std::array<TeamCommand, kTeams> cmds{};
  cmds[kHome].mode = 1;
  cmds[kHome].roles = {0, 1, 2, 3, 4};
  Call call;
  call.kind = CallKind::kDisallowedGoal;
  call.team = kAway;
  call.foul = FoulKind::kGoalAreaAttackers;
  call.rule = CallRule::kGoalAreaAttackers;
  call.restart = RestartKind::kGoalKick;
  call.restart_team = kHome;
  call.own_goal = true;
  call.spot = {0.25, -0.5};
  const TickRecord t = MakeTickRecord(w, cmds, &call);
  EXPECT_EQ(t.tick, 1234);
  EXPECT_EQ(t.time, w.time);
  EXPECT_EQ(t.half, 1);
  EXPECT_EQ(t.game_state, GameState::kPenaltyKick);
  EXPECT_EQ(t.score[kHome], 3);
  EXPECT_EQ(t.score[kAway], 255);  // saturates
  EXPECT_EQ(t.call, CallKind::kDisallowedGoal);
  EXPECT_EQ(t.call_team, kAway);
  EXPECT_EQ(t.foul, FoulKind::kGoalAreaAttackers);
  EXPECT_EQ(t.call_rule, CallRule::kGoalAreaAttackers);
  EXPECT_EQ(t.restart, RestartKind::kGoalKick);
  EXPECT_EQ(t.restart_team, kHome);
  EXPECT_TRUE(t.own_goal);
  EXPECT_EQ(t.spot, call.spot);
  EXPECT_EQ(t.ball, w.ball.pos);
  EXPECT_EQ(t.robot_pos[kAway][4], w.robots[kAway][4].pos);
  EXPECT_EQ(t.robot_heading[kAway][4], 2.5);
  EXPECT_EQ(t.ball_vel, w.ball.vel);
  EXPECT_EQ(t.robot_vel[kAway][4], w.robots[kAway][4].vel);
  EXPECT_EQ(t.robot_angular_vel[kAway][4], -12.5);
  EXPECT_EQ(t.robot_vel[kHome][1], w.robots[kHome][1].vel);
  EXPECT_EQ(t.robot_angular_vel[kHome][1], 0.0);
  EXPECT_EQ(t.mode[kHome], 1);
  EXPECT_EQ(t.mode[kAway], kNoLabel);
  EXPECT_EQ(t.roles[kHome][3], 3);
  EXPECT_EQ(t.roles[kAway][0], kNoLabel);
  const TickRecord none = MakeTickRecord(w, cmds, nullptr);
  EXPECT_EQ(none.call, CallKind::kNone);
  EXPECT_EQ(none.call_team, -1);
  EXPECT_EQ(none.call_rule, CallRule::kNone);
  EXPECT_EQ(none.restart, RestartKind::kNone);
  EXPECT_EQ(none.restart_team, -1);
}

TEST(Replay, GameStateNamesAreSnakeCase) {
  EXPECT_STREQ(GameStateName(GameState::kPlay), "play");
  EXPECT_STREQ(GameStateName(GameState::kFreeBall), "free_ball");
  EXPECT_STREQ(GameStateName(GameState::kPlaceKick), "place_kick");
  EXPECT_STREQ(GameStateName(GameState::kPenaltyKick), "penalty_kick");
  EXPECT_STREQ(GameStateName(GameState::kFreeKick), "free_kick");
  EXPECT_STREQ(GameStateName(GameState::kGoalKick), "goal_kick");
}

}  // namespace
}  // namespace pitchlab
