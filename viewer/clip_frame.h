// One frame of a clip (`pitchlab view REPLAY --mp4/--gif`, viewer/
// clip_export.h) as an SVG picture in pixels: what the browser viewer draws for a tick
// (viewer_field.js: the field, goals tinted with their defender's colour, the ball and
// its trail, robots as oriented squares with a heading bar and wedge and their number),
// with the viewer's scoreboard as a band above the field (team names, shown score, match
// clock, half, and the latest call for BANNER_SECONDS). Colours, the margin and the trail
// are the viewer's; the geometry and body sizes are the replay's (SceneFromReplayHeader).
// The SVG is a pure function of the replay, the layout and the tick: no clock, no locale,
// no randomness, so the same inputs give the same bytes.
#pragma once

#include <cstddef>
#include <string>

#include "engine/replay.h"
#include "viewer/viewer_page.h"

namespace pitchlab {

// World (m; origin at the field centre, y up) to pixels (origin top left, y down) for a
// picture `width` px wide: the field with the viewer's margin fills the width, below a
// scoreboard band of `band` px; `height` is rounded up to an even number (libx264's
// yuv420p needs even sides; the extra row is background).
struct ClipLayout {
  int width = 0, height = 0;              // (px)
  int band = 0;                           // scoreboard height above the field (px)
  double scale = 0.0;                     // pixels per metre
  double centre_x = 0.0, centre_y = 0.0;  // the field centre (px)

  double Px(double x) const { return centre_x + x * scale; }
  double Py(double y) const { return centre_y - y * scale; }
};
// Throws std::invalid_argument when `width` is not positive.
ClipLayout MakeClipLayout(const ViewerScene& scene, int width);

// The row of `replay.ticks` shown at match time `t` (s), as the viewer's "#t=" link picks
// it: the first tick whose time is at least t (within 1e-9 s), the last one past the end,
// the first one before the start. The replay must have a tick.
std::size_t TickIndexAtTime(const Replay& replay, double t);

// The SVG (UTF-8, one document, ending in '\n') of row `index` of `replay`. Elements the
// tests look for: <circle id="ball" cx cy r>, and per robot <g id="home-R"|"away-R"
// transform="translate(PX,PY) rotate(DEG)"> (DEG clockwise on screen, i.e. minus the
// heading), coordinates with 2 decimals.
std::string ClipFrameSvg(const Replay& replay, const ViewerScene& scene,
                         const ClipLayout& layout, std::size_t index);

}  // namespace pitchlab
