// The JSON-lines export of replays (ExportReplayJsonl, engine/replay.h): a header line,
// one line per tick of the quantised values (velocities too, from version 4 on),
// byte-stable output.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/replay.h"
#include "tests/engine/replay_test_util.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::MakeReplay;
using testing::TempPath;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Replay, JsonlHasAHeaderLineAndOneParsableLinePerTick) {
  const Replay r = MakeReplay(40);
  std::ostringstream out;
  ExportReplayJsonl(r, out);
  const std::string text = out.str();
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const std::vector<std::string> lines = Lines(text);
  ASSERT_EQ(lines.size(), 1 + r.ticks.size());

  const auto head = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(head.at("type"), "header");
  EXPECT_EQ(head.at("home").at("name"), r.header.home_name);
  EXPECT_EQ(head.at("away").at("name"), r.header.away_name);
  EXPECT_EQ(head.at("home").at("roles").size(), 3u);
  EXPECT_EQ(head.at("ticks"), 40);
  EXPECT_EQ(head.at("match_hash"), "0123456789abcdef");
  EXPECT_EQ(head.at("seed").get<std::uint64_t>(), r.header.seed);
  EXPECT_EQ(head.at("version"), kReplayVersion);
  EXPECT_EQ(head.at("record_bytes"), kReplayRecordBytes);

  for (std::size_t i = 0; i < r.ticks.size(); ++i) {
    SCOPED_TRACE("tick " + std::to_string(i));
    const TickRecord q = QuantiseTick(r.ticks[i]);
    const auto j = nlohmann::json::parse(lines[i + 1]);
    EXPECT_EQ(j.at("tick"), q.tick);
    EXPECT_NEAR(j.at("time").get<double>(), q.time, 1e-6);
    EXPECT_EQ(j.at("half"), q.half);
    EXPECT_EQ(j.at("game_state"), GameStateName(q.game_state));
    EXPECT_EQ(j.at("score"), nlohmann::json::array({q.score[0], q.score[1]}));
    EXPECT_EQ(j.contains("call"), q.call != CallKind::kNone);
    EXPECT_EQ(j.contains("call_team"), q.call != CallKind::kNone);
    if (q.call == CallKind::kFoul) {
      EXPECT_EQ(j.at("call"), "foul");
      EXPECT_EQ(j.at("call_team"), q.call_team);
      EXPECT_EQ(j.at("foul"), "goalkeeper_charge");
      EXPECT_EQ(j.at("rule"), "goalkeeper_charge");
      EXPECT_EQ(j.at("restart"), "goal_kick");
      EXPECT_EQ(j.at("restart_team"), 1 - q.call_team);
      EXPECT_FALSE(j.contains("spot"));
    }
    if (q.call == CallKind::kFreeBall) {
      EXPECT_EQ(j.at("call"), "free_ball");
      EXPECT_EQ(j.at("call_team"), -1);
      EXPECT_FALSE(j.contains("foul"));
      EXPECT_EQ(j.at("rule"), CallRuleName(q.call_rule));
      EXPECT_EQ(j.at("restart"), "free_ball");
      EXPECT_EQ(j.at("restart_team"), -1);
      EXPECT_DOUBLE_EQ(j.at("spot")[0].get<double>(), q.spot.x);
      EXPECT_DOUBLE_EQ(j.at("spot")[1].get<double>(), q.spot.y);
    }
    if (q.call == CallKind::kGoal) {
      EXPECT_EQ(j.at("rule"), "goal");
      EXPECT_EQ(j.at("restart"), "kick_off");
      EXPECT_EQ(j.at("own_goal"), q.own_goal);
    }
    EXPECT_EQ(j.contains("rule"), q.call != CallKind::kNone);
    // 4 decimals hold 0.1 mm units exactly.
    EXPECT_DOUBLE_EQ(j.at("ball")[0].get<double>(), q.ball.x);
    EXPECT_DOUBLE_EQ(j.at("ball")[1].get<double>(), q.ball.y);
    const auto& away = j.at("robots").at("away");
    ASSERT_EQ(away.size(), 5u);
    EXPECT_DOUBLE_EQ(away[3][0].get<double>(), q.robot_pos[kAway][3].x);
    EXPECT_DOUBLE_EQ(away[3][1].get<double>(), q.robot_pos[kAway][3].y);
    EXPECT_NEAR(away[3][2].get<double>(), q.robot_heading[kAway][3], 1e-6);
    // 3 decimals hold mm/s units exactly, 2 decimals 0.01 rad/s units.
    EXPECT_DOUBLE_EQ(j.at("ball_vel")[0].get<double>(), q.ball_vel.x);
    EXPECT_DOUBLE_EQ(j.at("ball_vel")[1].get<double>(), q.ball_vel.y);
    for (int team = 0; team < kTeams; ++team) {
      const auto& vel = j.at("robot_vel").at(team == kHome ? "home" : "away");
      ASSERT_EQ(vel.size(), 5u);
      for (int k = 0; k < kRobotsPerTeam; ++k) {
        ASSERT_EQ(vel[k].size(), 3u);
        EXPECT_DOUBLE_EQ(vel[k][0].get<double>(), q.robot_vel[team][k].x);
        EXPECT_DOUBLE_EQ(vel[k][1].get<double>(), q.robot_vel[team][k].y);
        EXPECT_DOUBLE_EQ(vel[k][2].get<double>(), q.robot_angular_vel[team][k]);
      }
    }
    const std::string home_mode =
        q.mode[kHome] == kNoLabel ? "" : r.header.labels[kHome].modes[q.mode[kHome]];
    EXPECT_EQ(j.at("mode").at("home"), home_mode);
    const std::uint8_t role = q.roles[kHome][1];
    const std::string home_role = role == kNoLabel ? ""
                                  : role < 3       ? r.header.labels[kHome].roles[role]
                                                   : "#" + std::to_string(role);
    EXPECT_EQ(j.at("roles").at("home")[1], home_role);
    EXPECT_EQ(j.at("roles").at("away").size(), 5u);
  }
}

TEST(Replay, JsonlIsByteStableAcrossExportsAndAReadBack) {
  const Replay r = MakeReplay(60);
  std::ostringstream a, b, c;
  ExportReplayJsonl(r, a);
  ExportReplayJsonl(r, b);
  EXPECT_EQ(a.str(), b.str());
  const std::string path = TempPath("stable.plr");
  WriteReplay(r, path);
  ExportReplayJsonl(ReadReplay(path), c);
  fs::remove(path);
  EXPECT_EQ(a.str(), c.str());
}

TEST(Replay, JsonlOfAReplayWithoutVelocitiesLeavesThemOut) {
  const Replay r = MakeReplay(30);
  std::ostringstream now;
  ExportReplayJsonl(r, now);
  for (std::uint32_t version : {1u, 2u, 3u}) {
    SCOPED_TRACE("version " + std::to_string(version));
    const Replay old =
        ParseReplay(testing::OldVersionBytes(r, version, TempPath("old.plr")), "old.plr");
    std::ostringstream out;
    ExportReplayJsonl(old, out);
    const std::vector<std::string> lines = Lines(out.str());
    const std::vector<std::string> new_lines = Lines(now.str());
    ASSERT_EQ(lines.size(), new_lines.size());
    const auto head = nlohmann::json::parse(lines[0]);
    EXPECT_EQ(head.at("version"), version);  // the file's, not this build's
    EXPECT_EQ(head.at("record_bytes"), ReplayRecordBytes(version));
    for (std::size_t i = 1; i < lines.size(); ++i) {
      auto j = nlohmann::json::parse(lines[i]);
      EXPECT_FALSE(j.contains("ball_vel"));
      EXPECT_FALSE(j.contains("robot_vel"));
      if (version < 3) continue;  // the calls differ too
      // Otherwise the line of the version 4 export without its velocities.
      auto k = nlohmann::json::parse(new_lines[i]);
      k.erase("ball_vel");
      k.erase("robot_vel");
      EXPECT_EQ(j, k) << i;
    }
  }
}

}  // namespace
}  // namespace pitchlab
