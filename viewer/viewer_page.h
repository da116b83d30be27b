// The replay viewer: one self-contained HTML page (no network, no external files) that
// plays a recorded match in a browser. The page's HTML, CSS and JavaScript are the files
// viewer.html, viewer.css and viewer_replay.js, viewer_field.js and viewer.js beside this
// header, embedded into the binary at build time (viewer/embed_viewer.cmake);
// the replay is embedded into the page as one compact JSON object (ViewerReplayJson).
#pragma once

#include <string>

#include "engine/field_geometry.h"
#include "engine/replay.h"

namespace pitchlab {

// What the page needs to draw the field and the bodies, recovered from a replay's
// header: the geometry and body sizes come from the header's config_json read by
// MatchConfigFromJson (missing keys from its preset), else, when that cannot be read,
// from the FieldPreset named by the header (else "mirosot"); the header's field length
// and width always win.
struct ViewerScene {
  FieldGeometry field;
  double robot_size = 0.075;     // side of a robot's square body (m)
  double ball_radius = 0.02135;  // (m)
};
ViewerScene SceneFromReplayHeader(const ReplayHeader& header);

// The replay as the page reads it, one JSON object (UTF-8, no newline, "<" escaped so it
// can sit inside a <script> element). Keys:
//   "format":"pitchlab-viewer", "version":2,
//   "home"/"away": {"name", "modes":[...], "roles":[...]} (label names as in the replay),
//   "field": FieldGeometryJson (engine/match_config_json.h): "name", then every length
//            (m) by its C++ name,
//   "robot_size", "ball_radius" (m), "hz" (decisions/s), "half_duration" (s),
//   "seed" and "match_hash" (strings: decimal seed, 16 hex digits),
//   "states", "calls", "fouls", "rules", "restarts": the names of the GameState /
//   CallKind / FoulKind / CallRule / RestartKind values,
//   "n": K ticks, then per-tick columns, each a flat array in tick order:
//   "tick" [K], "time" [K] (s, 3 decimals), "half" [K], "state" [K] (index into
//   "states"), "score" [2K] (home, away as recorded, i.e. before this tick's call),
//   "mode" [2K] and "roles" [10K] (label indices, -1 for none; home robots 0..4 then away
//   robots 0..4), "ball" [2K] (x, y in m, 3 decimals), "robots" [30K] (x, y in m with 3
//   decimals and heading in rad with 3 decimals, home robots 0..4 then away 0..4),
// and "events": [[i, call, team, foul, rule, restart, restart_team, own_goal (0/1),
// spot_x, spot_y (m)], ...] for every tick i (0-based row) with a call (replays before
// version 3 give rule and restart 0, restart_team -1, own_goal 0, spot 0, 0).
// Positions are in the world frame (origin at the field centre, x along the length).
// Deterministic: the same replay gives the same bytes.
std::string ViewerReplayJson(const Replay& replay);

// The whole page for `replay`: the embedded template with the CSS, the script and the
// replay JSON filled in, and the title naming the teams.
std::string ViewerHtml(const Replay& replay);

}  // namespace pitchlab
