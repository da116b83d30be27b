// The JSON-lines export of replays (ExportReplayJsonl, engine/replay.h): a header line,
// one line per tick of the quantised values, byte-stable output.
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

}  // namespace
}  // namespace pitchlab
