#include "viewer/viewer_page.h"

#include <fmt/format.h>

#include <cstdint>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "base/number_format.h"
#include "engine/match_config_json.h"
#include "engine/referee/call.h"
#include "engine/world_state.h"
#include "pitchlab_viewer_assets.h"  // generated: kViewer{Html,Css,Js,JsTags}

namespace pitchlab {
namespace {

using nlohmann::json;

// A JSON string literal; invalid UTF-8 (a strategy name is free text) is replaced
// rather than thrown on.
std::string Quoted(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

int LabelOrMinusOne(std::uint8_t index) {
  return index == kNoLabel ? -1 : static_cast<int>(index);
}

std::string TeamJson(const std::string& name, const LabelSet& labels) {
  std::string out = "{\"name\":" + Quoted(name) + ",\"modes\":[";
  for (std::size_t i = 0; i < labels.modes.size(); ++i) {
    if (i > 0) out += ',';
    out += Quoted(labels.modes[i]);
  }
  out += "],\"roles\":[";
  for (std::size_t i = 0; i < labels.roles.size(); ++i) {
    if (i > 0) out += ',';
    out += Quoted(labels.roles[i]);
  }
  return out + "]}";
}

// The field group of the match-condition table, as MatchConfigJson writes it.
std::string FieldJson(const FieldGeometry& f) {
  return FieldGeometryJson(f).dump(-1, ' ', false, json::error_handler_t::replace);
}

// The names of enum values 0..count-1, as a JSON array.
template <typename Enum, typename NameFn>
std::string NamesJson(int count, NameFn name) {
  std::string out = "[";
  for (int i = 0; i < count; ++i) {
    if (i > 0) out += ',';
    out += Quoted(name(static_cast<Enum>(i)));
  }
  return out + "]";
}

// Appends `"key":[...]` with one or more values per tick, produced by `emit(out, tick)`.
template <typename Emit>
void AppendColumn(std::string& out, const char* key, const std::vector<TickRecord>& ticks,
                  Emit emit) {
  out += fmt::format(",\"{}\":[", key);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (i > 0) out += ',';
    emit(out, ticks[i]);
  }
  out += ']';
}

// Replaces the first `marker` at or after `*from` and moves `*from` past the inserted
// text, so text inserted earlier (a team name, say) is never searched for markers.
void ReplaceMarker(std::string& page, std::size_t* from, std::string_view marker,
                   std::string_view text) {
  const std::size_t at = page.find(marker, *from);
  if (at == std::string::npos) {
    // The template is ours and built in: a missing marker is a build defect.
    throw std::logic_error("viewer template lacks the marker '" + std::string(marker) +
                           "'");
  }
  page.replace(at, marker.size(), text);
  *from = at + text.size();
}

}  // namespace

ViewerScene SceneFromReplayHeader(const ReplayHeader& header) {
  MatchConfig config;
  try {
    config = MatchConfigFromJson(header.config_json);
  } catch (const std::invalid_argument&) {
    // Not a config this version reads (not JSON, keys of a newer version): the preset
    // the header names, else the nearest we know under the header's name.
    try {
      config.field = FieldPreset(header.field_name);
    } catch (const std::invalid_argument&) {
      config.field.name = header.field_name;
    }
  }
  ViewerScene scene;
  scene.field = config.field;
  scene.robot_size = config.robot.size;
  scene.ball_radius = config.ball.radius;
  scene.field.length = header.field_length;
  scene.field.width = header.field_width;
  return scene;
}

namespace {

// The page's per-tick columns (JSON arrays, one value or tuple per tick).
void AppendColumns(std::string& out, const std::vector<TickRecord>& ticks) {
  AppendColumn(out, "tick", ticks,
               [](std::string& o, const TickRecord& t) { o += std::to_string(t.tick); });
  AppendColumn(out, "time", ticks,
               [](std::string& o, const TickRecord& t) { AppendFixed(o, t.time, 3); });
  AppendColumn(out, "half", ticks, [](std::string& o, const TickRecord& t) {
    o += std::to_string(static_cast<int>(t.half));
  });
  AppendColumn(out, "state", ticks, [](std::string& o, const TickRecord& t) {
    o += std::to_string(static_cast<int>(t.game_state));
  });
  AppendColumn(out, "score", ticks, [](std::string& o, const TickRecord& t) {
    o += fmt::format("{},{}", t.score[kHome], t.score[kAway]);
  });
  AppendColumn(out, "mode", ticks, [](std::string& o, const TickRecord& t) {
    o += fmt::format("{},{}", LabelOrMinusOne(t.mode[kHome]),
                     LabelOrMinusOne(t.mode[kAway]));
  });
  AppendColumn(out, "roles", ticks, [](std::string& o, const TickRecord& t) {
    for (int team = 0; team < kTeams; ++team) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        if (team + r > 0) o += ',';
        o += std::to_string(LabelOrMinusOne(t.roles[team][r]));
      }
    }
  });
  AppendColumn(out, "ball", ticks, [](std::string& o, const TickRecord& t) {
    AppendFixed(o, t.ball.x, 3);
    o += ',';
    AppendFixed(o, t.ball.y, 3);
  });
  AppendColumn(out, "robots", ticks, [](std::string& o, const TickRecord& t) {
    for (int team = 0; team < kTeams; ++team) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        if (team + r > 0) o += ',';
        AppendFixed(o, t.robot_pos[team][r].x, 3);
        o += ',';
        AppendFixed(o, t.robot_pos[team][r].y, 3);
        o += ',';
        AppendFixed(o, t.robot_heading[team][r], 3);
      }
    }
  });
}

// Every call: [tick index, call, team, foul, rule, restart, restart team, own goal (0/1),
// spot x, spot y (m, 4 decimals)].
void AppendEvents(std::string& out, const std::vector<TickRecord>& ticks) {
  out += ",\"events\":[";
  bool first = true;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const TickRecord& t = ticks[i];
    if (t.call == CallKind::kNone) continue;
    if (!first) out += ',';
    first = false;
    out += fmt::format("[{},{},{},{},{},{},{},{},", i, static_cast<int>(t.call),
                       static_cast<int>(t.call_team), static_cast<int>(t.foul),
                       static_cast<int>(t.call_rule), static_cast<int>(t.restart),
                       static_cast<int>(t.restart_team), t.own_goal ? 1 : 0);
    AppendFixed(out, t.spot.x, 4);
    out += ',';
    AppendFixed(out, t.spot.y, 4);
    out += ']';
  }
  out += "]";
}

// '<' only occurs inside JSON strings (names); escaped, "</script>" cannot end the
// page's data block early.
std::string EscapeForScript(const std::string& json) {
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

}  // namespace

std::string ViewerReplayJson(const Replay& replay) {
  const ReplayHeader& h = replay.header;
  const ViewerScene scene = SceneFromReplayHeader(h);
  const std::vector<TickRecord>& ticks = replay.ticks;
  std::string out;
  // About 230 bytes a tick; reserving avoids re-copying a multi-megabyte string.
  out.reserve(4096 + ticks.size() * 240);
  out += "{\"format\":\"pitchlab-viewer\",\"version\":2";
  out += ",\"home\":" + TeamJson(h.home_name, h.labels[kHome]);
  out += ",\"away\":" + TeamJson(h.away_name, h.labels[kAway]);
  out += ",\"field\":" + FieldJson(scene.field);
  out += ",\"robot_size\":";
  AppendFixed(out, scene.robot_size, 4);
  out += ",\"ball_radius\":";
  AppendFixed(out, scene.ball_radius, 5);
  out += fmt::format(",\"hz\":{},\"half_duration\":{}", h.decision_hz, h.half_duration);
  out += fmt::format(",\"seed\":\"{}\",\"match_hash\":\"{:016x}\"", h.seed,
                     replay.match_hash);
  // GameState has no kCount: its six values are the SimuroSot gameState codes 0..5.
  out += ",\"states\":" + NamesJson<GameState>(6, GameStateName);
  out += ",\"calls\":" +
         NamesJson<CallKind>(static_cast<int>(CallKind::kFullTime) + 1, CallKindName);
  out += ",\"fouls\":" +
         NamesJson<FoulKind>(static_cast<int>(FoulKind::kCount), FoulKindName);
  out += ",\"rules\":" +
         NamesJson<CallRule>(static_cast<int>(CallRule::kCount), CallRuleName);
  out += ",\"restarts\":" +
         NamesJson<RestartKind>(static_cast<int>(RestartKind::kFreeBall) + 1,
                                RestartKindName);
  out += fmt::format(",\"n\":{}", ticks.size());
  AppendColumns(out, ticks);
  AppendEvents(out, ticks);
  out += "}";
  return EscapeForScript(out);
}

std::string ViewerHtml(const Replay& replay) {
  std::string page(viewer_assets::kViewerHtml);
  const std::string title = replay.header.home_name + " vs " + replay.header.away_name;
  std::string escaped_title;
  for (const char c : title) {
    switch (c) {
      case '<':
        escaped_title += "&lt;";
        break;
      case '>':
        escaped_title += "&gt;";
        break;
      case '&':
        escaped_title += "&amp;";
        break;
      case '"':
        escaped_title += "&quot;";
        break;
      default:
        escaped_title += c;
    }
  }
  // The markers in the order they appear in viewer.html. The page links viewer.css and
  // the scripts so that it also opens from the source folder while being worked on.
  std::size_t from = 0;
  ReplaceMarker(page, &from, "@PITCHLAB_TITLE@", escaped_title);
  ReplaceMarker(page, &from, "<link rel=\"stylesheet\" href=\"viewer.css\">",
                "<style>\n" + std::string(viewer_assets::kViewerCss) + "</style>");
  ReplaceMarker(page, &from, "@PITCHLAB_REPLAY_JSON@", ViewerReplayJson(replay));
  ReplaceMarker(page, &from, viewer_assets::kViewerJsTags,
                "<script>\n" + std::string(viewer_assets::kViewerJs) + "</script>");
  return page;
}

}  // namespace pitchlab
