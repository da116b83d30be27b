#include "engine/replay_calls.h"

#include <fmt/format.h>

#include "engine/match_config_json.h"

namespace pitchlab {
namespace {

const char* TeamWord(int team) {
  return team == kHome ? "home" : team == kAway ? "away" : "-";
}

}  // namespace

std::vector<CallEntry> CallsOf(const std::vector<TickRecord>& ticks,
                               const FieldGeometry& field) {
  std::vector<CallEntry> out;
  for (const TickRecord& t : ticks) {
    if (t.call == CallKind::kNone) continue;
    CallEntry c;
    c.tick = t.tick;
    c.time = t.time;
    c.kind = t.call;
    c.team = t.call_team;
    c.foul = t.foul;
    c.rule = t.call_rule;
    c.restart = t.restart;
    c.restart_team = t.restart_team;
    c.own_goal = t.own_goal;
    if (t.call == CallKind::kFreeBall) {
      c.called_at = t.spot;
      c.spot = FreeBallSpot(field, t.spot);
    }
    c.score_after = {t.score[kHome], t.score[kAway]};
    // The record's score is the one before its call; a goal counts from its own tick.
    if (t.call == CallKind::kGoal && (t.call_team == kHome || t.call_team == kAway)) {
      ++c.score_after[t.call_team];
    }
    out.push_back(c);
    if (t.clock_call) {
      // The clock's call on the same tick, after the referee's (replay.h, clock_call).
      CallEntry clock = c;
      const bool full = t.half == 1;
      clock.kind = full ? CallKind::kFullTime : CallKind::kHalfTime;
      clock.rule = full ? CallRule::kFullTime : CallRule::kHalfTime;
      clock.team = -1;
      clock.foul = FoulKind::kNone;
      clock.own_goal = false;
      clock.spot = {};
      clock.called_at = {};
      out.push_back(clock);  // restart and score as the record has them
    }
  }
  return out;
}

std::vector<CallEntry> CallsOf(const Replay& replay) {
  const FieldGeometry field = replay.header.config_json.empty()
                                  ? FieldGeometry{}
                                  : MatchConfigFromJson(replay.header.config_json).field;
  return CallsOf(replay.ticks, field);
}

std::string CallText(const CallEntry& c) {
  std::string s =
      fmt::format("tick {}  {:.3f} s  {}  team {}  rule {}", c.tick, c.time,
                  CallKindName(c.kind), TeamWord(c.team), CallRuleName(c.rule));
  if (c.foul != FoulKind::kNone) s += fmt::format("  foul {}", FoulKindName(c.foul));
  s += fmt::format("  restart {}", RestartKindName(c.restart));
  if (c.restart != RestartKind::kNone) {
    s += c.restart_team < 0 ? std::string(" for nobody")
                            : std::string(" for ") + TeamWord(c.restart_team);
  }
  if (c.kind == CallKind::kFreeBall) {
    s += fmt::format(" at ({:.4f}, {:.4f}), called at ({:.4f}, {:.4f})", c.spot.x,
                     c.spot.y, c.called_at.x, c.called_at.y);
  }
  s += fmt::format("  score {}-{}", c.score_after[kHome], c.score_after[kAway]);
  if (c.own_goal) s += " own_goal";
  if (c.kind == CallKind::kDisallowedGoal) s += " disallowed";
  return s;
}

nlohmann::ordered_json CallJson(const CallEntry& c) {
  nlohmann::ordered_json j;
  j["tick"] = c.tick;
  j["time"] = c.time;
  j["kind"] = CallKindName(c.kind);
  j["team"] = c.team;
  j["foul"] = FoulKindName(c.foul);
  j["rule"] = CallRuleName(c.rule);
  j["restart"] = RestartKindName(c.restart);
  j["restart_team"] = c.restart_team;
  if (c.kind == CallKind::kFreeBall) {
    j["spot"] = {c.spot.x, c.spot.y};
    j["called_at"] = {c.called_at.x, c.called_at.y};
  } else {
    j["spot"] = nullptr;
    j["called_at"] = nullptr;
  }
  j["score"] = {c.score_after[kHome], c.score_after[kAway]};
  j["own_goal"] = c.own_goal;
  j["disallowed"] = c.kind == CallKind::kDisallowedGoal;
  return j;
}

}  // namespace pitchlab
