// The referee's calls of a recorded match or scenario, as `pitchlab replay` and
// `pitchlab scenario` list them: one entry per tick record with a call, with the
// score after the call (records hold the score before their tick's call), and the
// clock's call after it when the half or the match ended on that tick too
// (TickRecord::clock_call).
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/field_geometry.h"
#include "engine/replay.h"

namespace pitchlab {

struct CallEntry {
  std::int64_t tick = 0;
  double time = 0.0;  // match clock (s)
  CallKind kind = CallKind::kNone;
  int team = -1;  // see CallKind
  FoulKind foul = FoulKind::kNone;
  CallRule rule = CallRule::kNone;
  RestartKind restart = RestartKind::kNone;
  int restart_team = -1;  // -1: nobody's
  bool own_goal = false;
  Vec2 spot;       // (m) free balls only: where the ball is placed for the restart
  Vec2 called_at;  // (m) free balls only: the ball's position when called
  std::array<int, kTeams> score_after{0, 0};
};

// `field`: the match's, for a free ball's restart spot (the free-ball spot of the quarter
// holding the ball when called, FreeBallSpot).
std::vector<CallEntry> CallsOf(const std::vector<TickRecord>& ticks,
                               const FieldGeometry& field);
// The same for a whole replay, on the field of the match config its header records.
std::vector<CallEntry> CallsOf(const Replay& replay);

// One line, no newline, e.g.
//   "tick 123  2.050 s  free_ball  team -  rule wall_pin  restart free_ball for nobody
//    at (1.0200, -0.8500)  score 0-0"
// then " own_goal" / " disallowed" when they apply.
std::string CallText(const CallEntry& c);

// {"tick","time","kind","team","foul","rule","restart","restart_team","spot" (free
// balls, else null),"score":[h,a],"own_goal","disallowed"}: team -1 for none.
nlohmann::ordered_json CallJson(const CallEntry& c);

}  // namespace pitchlab
