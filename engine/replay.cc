#include "engine/replay.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>

#include "base/crc32.h"
#include "base/json_error.h"
#include "base/text_file.h"
#include "engine/replay_codec.h"

namespace pitchlab {
namespace {

using nlohmann::json;
using namespace replay_codec;

json LabelsToJson(const std::string& name, const LabelSet& labels) {
  return json{{"name", name}, {"modes", labels.modes}, {"roles", labels.roles}};
}

void PutPosition(std::string& out, double metres) {
  replay_codec::PutU32(out,
                       static_cast<std::uint32_t>(replay_codec::PositionUnits(metres)));
}

void PutRecord(std::string& out, const TickRecord& raw, const std::string& path) {
  if (const std::string e = RecordRangeError(raw); !e.empty()) {
    throw std::invalid_argument("WriteReplay '" + path + "': tick " +
                                std::to_string(raw.tick) + ": " + e);
  }
  const TickRecord t = QuantiseTick(raw);  // validates every position and heading
  replay_codec::PutU64(out, static_cast<std::uint64_t>(t.tick));
  replay_codec::PutU64(out, std::bit_cast<std::uint64_t>(t.time));
  replay_codec::PutU8(out, t.half);
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.game_state));
  for (std::uint8_t s : t.score) replay_codec::PutU8(out, s);
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.call));
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.call_team));
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.foul));
  for (std::uint8_t m : t.mode) replay_codec::PutU8(out, m);
  for (const auto& team_roles : t.roles) {
    for (std::uint8_t r : team_roles) replay_codec::PutU8(out, r);
  }
  PutPosition(out, t.ball.x);
  PutPosition(out, t.ball.y);
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const Vec2 p = t.robot_pos[team][r];
      PutPosition(out, p.x);
      PutPosition(out, p.y);
      replay_codec::PutU16(out, replay_codec::HeadingUnits(t.robot_heading[team][r]));
    }
  }
  // Version 3: the call's rule and restart, the own-goal flag and the spot.
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.call_rule));
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.restart));
  replay_codec::PutU8(out, static_cast<std::uint8_t>(t.restart_team));
  replay_codec::PutU8(out,
                      static_cast<std::uint8_t>((t.own_goal ? kOwnGoalFlag : 0) |
                                                (t.clock_call ? kClockCallFlag : 0)));
  PutPosition(out, t.spot.x);
  PutPosition(out, t.spot.y);
  // Version 4: the ball's and every robot's velocity and turn rate (already quantised,
  // so these cannot throw).
  auto put_rate = [&out](std::int16_t units) {
    replay_codec::PutU16(out, static_cast<std::uint16_t>(units));
  };
  put_rate(replay_codec::VelocityUnits(t.ball_vel.x));
  put_rate(replay_codec::VelocityUnits(t.ball_vel.y));
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      put_rate(replay_codec::VelocityUnits(t.robot_vel[team][r].x));
      put_rate(replay_codec::VelocityUnits(t.robot_vel[team][r].y));
      put_rate(replay_codec::TurnRateUnits(t.robot_angular_vel[team][r]));
    }
  }
}

}  // namespace

namespace replay_codec {

std::string RecordRangeError(const TickRecord& t) {
  auto out_of_range = [](const char* field, int value, int lo, int hi) {
    return std::string(field) + " = " + std::to_string(value) +
           " is out of range; allowed: " + std::to_string(lo) + ".." + std::to_string(hi);
  };
  const int state = static_cast<int>(t.game_state);
  if (state > static_cast<int>(GameState::kGoalKick)) {
    return out_of_range("game_state", state, 0, static_cast<int>(GameState::kGoalKick));
  }
  const int call = static_cast<int>(t.call);
  if (call > static_cast<int>(CallKind::kFullTime)) {
    return out_of_range("call", call, 0, static_cast<int>(CallKind::kFullTime));
  }
  if (t.call_team < -1 || t.call_team > 1) {
    return out_of_range("call_team", t.call_team, -1, 1);
  }
  const int foul = static_cast<int>(t.foul);
  if (foul >= static_cast<int>(FoulKind::kCount)) {
    return out_of_range("foul", foul, 0, static_cast<int>(FoulKind::kCount) - 1);
  }
  const int rule = static_cast<int>(t.call_rule);
  if (rule >= static_cast<int>(CallRule::kCount)) {
    return out_of_range("call_rule", rule, 0, static_cast<int>(CallRule::kCount) - 1);
  }
  const int restart = static_cast<int>(t.restart);
  if (restart > static_cast<int>(RestartKind::kFreeBall)) {
    return out_of_range("restart", restart, 0, static_cast<int>(RestartKind::kFreeBall));
  }
  if (t.restart_team < -1 || t.restart_team > 1) {
    return out_of_range("restart_team", t.restart_team, -1, 1);
  }
  return "";
}

}  // namespace replay_codec

json ReplayHeaderToJson(const ReplayHeader& h, std::uint32_t version) {
  json j;
  j["format"] = "pitchlab-replay";
  j["version"] = version;
  j["record_bytes"] = ReplayRecordBytes(version);
  j["home"] = LabelsToJson(h.home_name, h.labels[kHome]);
  j["away"] = LabelsToJson(h.away_name, h.labels[kAway]);
  j["field"] = {
      {"name", h.field_name}, {"length", h.field_length}, {"width", h.field_width}};
  j["decision_hz"] = h.decision_hz;
  j["half_duration"] = h.half_duration;
  j["seed"] = h.seed;
  j["config_json"] = h.config_json;
  return j;
}

TickRecord MakeTickRecord(const WorldState& world,
                          const std::array<TeamCommand, kTeams>& cmds, const Call* call) {
  TickRecord t;
  t.tick = world.tick;
  t.time = world.time;
  t.half = static_cast<std::uint8_t>(world.half);
  t.game_state = world.game_state;
  for (int team = 0; team < kTeams; ++team) {
    t.score[team] = static_cast<std::uint8_t>(std::clamp(world.score[team], 0, 255));
    t.mode[team] = cmds[team].mode;
    t.roles[team] = cmds[team].roles;
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      t.robot_pos[team][r] = world.robots[team][r].pos;
      t.robot_heading[team][r] = world.robots[team][r].heading;
      t.robot_vel[team][r] = world.robots[team][r].vel;
      t.robot_angular_vel[team][r] = world.robots[team][r].angular_vel;
    }
  }
  if (call != nullptr && call->kind != CallKind::kNone) {
    t.call = call->kind;
    t.call_team = static_cast<std::int8_t>(std::clamp(call->team, -1, 1));
    t.foul = call->foul;
    t.call_rule = call->rule;
    t.restart = call->restart;
    t.restart_team = static_cast<std::int8_t>(std::clamp(call->restart_team, -1, 1));
    t.own_goal = call->own_goal;
    t.spot = call->spot;
  }
  t.ball = world.ball.pos;
  t.ball_vel = world.ball.vel;
  return t;
}

TickRecord QuantiseTick(const TickRecord& t) {
  TickRecord q = t;
  const std::string where = "replay tick " + std::to_string(t.tick) + ": ";
  auto position = [&](double v, const std::string& field) {
    return replay_codec::PositionFromUnits(replay_codec::PositionUnits(v, where + field));
  };
  q.ball = {position(t.ball.x, "ball.x"), position(t.ball.y, "ball.y")};
  q.spot = {position(t.spot.x, "spot.x"), position(t.spot.y, "spot.y")};
  auto velocity = [&](double v, const std::string& field) {
    return replay_codec::VelocityFromUnits(replay_codec::VelocityUnits(v, where + field));
  };
  q.ball_vel = {velocity(t.ball_vel.x, "ball_vel.x"),
                velocity(t.ball_vel.y, "ball_vel.y")};
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const std::string body =
          "robot_pos[" + std::to_string(team) + "][" + std::to_string(r) + "]";
      q.robot_pos[team][r] = {position(t.robot_pos[team][r].x, body + ".x"),
                              position(t.robot_pos[team][r].y, body + ".y")};
      q.robot_heading[team][r] =
          replay_codec::HeadingFromUnits(replay_codec::HeadingUnits(
              t.robot_heading[team][r], where + "robot_heading[" + std::to_string(team) +
                                            "][" + std::to_string(r) + "]"));
      const std::string index =
          "[" + std::to_string(team) + "][" + std::to_string(r) + "]";
      q.robot_vel[team][r] = {
          velocity(t.robot_vel[team][r].x, "robot_vel" + index + ".x"),
          velocity(t.robot_vel[team][r].y, "robot_vel" + index + ".y")};
      q.robot_angular_vel[team][r] =
          replay_codec::TurnRateFromUnits(replay_codec::TurnRateUnits(
              t.robot_angular_vel[team][r], where + "robot_angular_vel" + index));
    }
  }
  return q;
}

TickRecord StoredAs(const TickRecord& t, std::uint32_t version) {
  TickRecord q = QuantiseTick(t);
  if (version < 3) {
    q.call_rule = CallRule::kNone;
    q.restart = RestartKind::kNone;
    q.restart_team = -1;
    q.own_goal = false;
    q.spot = {};
  }
  if (version < 4) {
    q.clock_call = false;
    q.ball_vel = {};
    q.robot_vel = {};
    q.robot_angular_vel = {};
  }
  return q;
}

void WriteReplay(const Replay& replay, const std::string& path, WriteTarget target) {
  std::string header;
  try {
    header = ReplayHeaderToJson(replay.header, kReplayVersion).dump();
  } catch (const json::exception& e) {
    throw std::invalid_argument("WriteReplay '" + path +
                                "': the header cannot be written as JSON (" +
                                JsonErrorText(e) + "); names must be valid UTF-8");
  }
  std::string out;
  out.reserve(kPreambleBytes + header.size() + replay.ticks.size() * kReplayRecordBytes +
              TrailerBytes(kReplayVersion));
  out.append(kMagic, sizeof kMagic);
  replay_codec::PutU32(out, kReplayVersion);
  replay_codec::PutU32(out, static_cast<std::uint32_t>(header.size()));
  out += header;
  for (const TickRecord& t : replay.ticks) PutRecord(out, t, path);
  out.append(kTrailerMagic, sizeof kTrailerMagic);
  replay_codec::PutU64(out, replay.ticks.size());
  replay_codec::PutU64(out, replay.match_hash);
  replay_codec::PutU32(out, Crc32(out));
  try {
    WriteFileAtomically(path, out, target);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(FileError(path, e.what()));
  }
}

}  // namespace pitchlab
