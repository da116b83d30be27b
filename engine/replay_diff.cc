#include "engine/replay_diff.h"

#include <algorithm>

#include "base/number_format.h"

namespace pitchlab {
namespace {

// Shortest round-trip text, so two different values never print the same.
std::string Text(double v) { return FormatDouble(v); }
std::string Text(std::int64_t v) { return std::to_string(v); }
std::string Text(int v) { return std::to_string(v); }
std::string Text(GameState v) { return GameStateName(v); }
std::string Text(CallKind v) { return CallKindName(v); }
std::string Text(FoulKind v) { return FoulKindName(v); }
std::string Text(CallRule v) { return CallRuleName(v); }
std::string Text(RestartKind v) { return RestartKindName(v); }
std::string Text(bool v) { return v ? "true" : "false"; }

const char* TeamName(int team) { return team == kHome ? "home" : "away"; }

// Records the first field that differs; later calls change nothing.
class FieldComparer {
 public:
  template <typename T>
  void operator()(const std::string& name, const T& a, const T& b) {
    if (found_ || a == b) return;
    found_ = true;
    field_ = name;
    first_ = Text(a);
    second_ = Text(b);
  }
  void operator()(const std::string& name, std::uint8_t a, std::uint8_t b) {
    (*this)(name, static_cast<int>(a), static_cast<int>(b));
  }
  void operator()(const std::string& name, std::int8_t a, std::int8_t b) {
    (*this)(name, static_cast<int>(a), static_cast<int>(b));
  }
  bool found() const { return found_; }
  TickDifference Difference(std::size_t index, std::int64_t tick) const {
    return {index, tick, field_, first_, second_};
  }

 private:
  bool found_ = false;
  std::string field_, first_, second_;
};

// Every field of TickRecord, in declaration order (keep in step with engine/replay.h;
// the operator== check in FirstTickDifference catches a field missing here).
void CompareFields(const TickRecord& a, const TickRecord& b, FieldComparer& cmp) {
  cmp("tick", a.tick, b.tick);
  cmp("time", a.time, b.time);
  cmp("half", a.half, b.half);
  cmp("game_state", a.game_state, b.game_state);
  for (int t = 0; t < kTeams; ++t) {
    cmp(std::string("score[") + TeamName(t) + "]", a.score[t], b.score[t]);
  }
  cmp("call", a.call, b.call);
  cmp("call_team", a.call_team, b.call_team);
  cmp("foul", a.foul, b.foul);
  cmp("call_rule", a.call_rule, b.call_rule);
  cmp("restart", a.restart, b.restart);
  cmp("restart_team", a.restart_team, b.restart_team);
  cmp("own_goal", a.own_goal, b.own_goal);
  cmp("clock_call", a.clock_call, b.clock_call);
  cmp("spot.x", a.spot.x, b.spot.x);
  cmp("spot.y", a.spot.y, b.spot.y);
  cmp("ball.x", a.ball.x, b.ball.x);
  cmp("ball.y", a.ball.y, b.ball.y);
  cmp("ball_vel.x", a.ball_vel.x, b.ball_vel.x);
  cmp("ball_vel.y", a.ball_vel.y, b.ball_vel.y);
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const std::string robot =
          std::string("[") + TeamName(t) + "][" + std::to_string(r) + "]";
      cmp("robot_pos" + robot + ".x", a.robot_pos[t][r].x, b.robot_pos[t][r].x);
      cmp("robot_pos" + robot + ".y", a.robot_pos[t][r].y, b.robot_pos[t][r].y);
      cmp("robot_heading" + robot, a.robot_heading[t][r], b.robot_heading[t][r]);
    }
  }
  for (int t = 0; t < kTeams; ++t) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const std::string robot =
          std::string("[") + TeamName(t) + "][" + std::to_string(r) + "]";
      cmp("robot_vel" + robot + ".x", a.robot_vel[t][r].x, b.robot_vel[t][r].x);
      cmp("robot_vel" + robot + ".y", a.robot_vel[t][r].y, b.robot_vel[t][r].y);
      cmp("robot_angular_vel" + robot, a.robot_angular_vel[t][r],
          b.robot_angular_vel[t][r]);
    }
  }
  for (int t = 0; t < kTeams; ++t) {
    cmp(std::string("mode[") + TeamName(t) + "]", a.mode[t], b.mode[t]);
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      cmp(std::string("roles[") + TeamName(t) + "][" + std::to_string(r) + "]",
          a.roles[t][r], b.roles[t][r]);
    }
  }
}

}  // namespace

std::optional<TickDifference> FirstTickDifference(const std::vector<TickRecord>& a,
                                                  const std::vector<TickRecord>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] == b[i]) continue;
    FieldComparer cmp;
    CompareFields(a[i], b[i], cmp);
    if (!cmp.found()) cmp("a field replay_diff.cc does not compare", 0, 1);
    return cmp.Difference(i, a[i].tick);
  }
  if (a.size() == b.size()) return std::nullopt;
  return TickDifference{n, n < a.size() ? a[n].tick : -1, "tick count",
                        std::to_string(a.size()), std::to_string(b.size())};
}

std::string Describe(const TickDifference& d) {
  return "first difference at record " + std::to_string(d.index) + " (tick " +
         std::to_string(d.tick) + "), field " + d.field + ": " + d.first + " vs " +
         d.second;
}

std::vector<TickRecord> Quantised(const std::vector<TickRecord>& ticks,
                                  std::uint32_t version) {
  std::vector<TickRecord> out;
  out.reserve(ticks.size());
  for (const TickRecord& t : ticks) out.push_back(StoredAs(t, version));
  return out;
}

}  // namespace pitchlab
