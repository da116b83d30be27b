// ExportReplayJsonl: a replay as JSON lines (format in engine/replay.h). Tick lines are
// written by hand with fixed decimals (std::to_chars, locale-independent), so the
// output is byte-stable; strings go through nlohmann::json for escaping.
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "base/number_format.h"
#include "engine/label_name.h"
#include "engine/replay.h"
#include "engine/replay_codec.h"

namespace pitchlab {
namespace {

void AppendString(std::string& out, const std::string& s) {
  out += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void AppendPoint(std::string& out, Vec2 p) {
  out += '[';
  AppendFixed(out, p.x, 4);
  out += ',';
  AppendFixed(out, p.y, 4);
  out += ']';
}

const char* TeamKey(int team) { return team == kHome ? "home" : "away"; }

// `opening` then "home":[[..],x5],"away":[[..],x5] (the closing brace is the caller's),
// each robot's array filled by `robot(team, r)`.
template <typename Robot>
void AppendPerRobot(std::string& out, const char* opening, const Robot& robot) {
  out += opening;
  for (int team = 0; team < kTeams; ++team) {
    if (team > 0) out += ',';
    out += '"';
    out += TeamKey(team);
    out += "\":[";
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      if (r > 0) out += ',';
      out += '[';
      robot(team, r);
      out += ']';
    }
    out += ']';
  }
}

// "vx,vy" in m/s with 3 decimals: a 1 mm/s unit exactly.
void AppendVelocity(std::string& out, Vec2 v) {
  AppendFixed(out, v.x, 3);
  out += ',';
  AppendFixed(out, v.y, 3);
}

void AppendTick(std::string& out, const TickRecord& raw, const ReplayHeader& header,
                bool velocities) {
  const TickRecord t = QuantiseTick(raw);
  out += "{\"tick\":";
  out += std::to_string(t.tick);
  out += ",\"time\":";
  AppendFixed(out, t.time, 6);
  out += ",\"half\":";
  out += std::to_string(t.half);
  out += ",\"game_state\":";
  AppendString(out, GameStateName(t.game_state));
  out += ",\"score\":[" + std::to_string(t.score[kHome]) + "," +
         std::to_string(t.score[kAway]) + "]";
  if (t.call != CallKind::kNone) {
    out += ",\"call\":";
    AppendString(out, CallKindName(t.call));
    out += ",\"call_team\":" + std::to_string(t.call_team);
    if (t.foul != FoulKind::kNone) {
      out += ",\"foul\":";
      AppendString(out, FoulKindName(t.foul));
    }
    out += ",\"rule\":";
    AppendString(out, CallRuleName(t.call_rule));
    out += ",\"restart\":";
    AppendString(out, RestartKindName(t.restart));
    out += ",\"restart_team\":" + std::to_string(t.restart_team);
    out += t.own_goal ? ",\"own_goal\":true" : ",\"own_goal\":false";
    // Only when it happens (a call on a half's last tick): other exports stay as they
    // were.
    if (t.clock_call) out += ",\"clock_call\":true";
    if (t.call == CallKind::kFreeBall) {
      out += ",\"spot\":";
      AppendPoint(out, t.spot);
    }
  }
  out += ",\"ball\":";
  AppendPoint(out, t.ball);
  if (velocities) {
    out += ",\"ball_vel\":[";
    AppendVelocity(out, t.ball_vel);
    out += ']';
  }
  AppendPerRobot(out, ",\"robots\":{", [&](int team, int r) {
    AppendFixed(out, t.robot_pos[team][r].x, 4);
    out += ',';
    AppendFixed(out, t.robot_pos[team][r].y, 4);
    out += ',';
    AppendFixed(out, t.robot_heading[team][r], 6);
  });
  if (velocities) {
    AppendPerRobot(out, "},\"robot_vel\":{", [&](int team, int r) {
      AppendVelocity(out, t.robot_vel[team][r]);
      out += ',';
      AppendFixed(out, t.robot_angular_vel[team][r], 2);  // a 0.01 rad/s unit
    });
  }
  out += "},\"mode\":{";
  for (int team = 0; team < kTeams; ++team) {
    if (team > 0) out += ',';
    out += '"';
    out += TeamKey(team);
    out += "\":";
    AppendString(out, LabelName(header.labels[team].modes, t.mode[team]));
  }
  out += "},\"roles\":{";
  for (int team = 0; team < kTeams; ++team) {
    if (team > 0) out += ',';
    out += '"';
    out += TeamKey(team);
    out += "\":[";
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      if (r > 0) out += ',';
      AppendString(out, LabelName(header.labels[team].roles, t.roles[team][r]));
    }
    out += ']';
  }
  out += "}}\n";
}

}  // namespace

void ExportReplayJsonl(const Replay& replay, std::ostream& out) {
  // The version of the file it came from: a reader can tell whether velocities are in.
  nlohmann::json head = ReplayHeaderToJson(replay.header, replay.version);
  head["ticks"] = replay.ticks.size();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(replay.match_hash));
  head["match_hash"] = hash;
  // "type" first, so a reader can tell the line apart at a glance; the rest in
  // nlohmann's (sorted, hence stable) key order.
  const std::string rest =
      head.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string line = "{\"type\":\"header\",";
  line.append(rest, 1);
  line += '\n';
  out << line;
  for (const TickRecord& t : replay.ticks) {
    line.clear();
    AppendTick(line, t, replay.header, replay.HasVelocities());
    out << line;
  }
  out.flush();
  if (!out)
    throw std::runtime_error("ExportReplayJsonl: writing to the output stream failed");
}

}  // namespace pitchlab
