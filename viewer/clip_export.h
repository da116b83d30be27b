// Clips of a replay: `pitchlab view REPLAY --mp4 OUT.mp4 --gif OUT.gif`. Each frame is
// drawn as SVG (clip_frame.h), rasterised by Debian's rsvg-convert (librsvg2-bin) and the
// frames are encoded by Debian's ffmpeg: H.264 (libx264, yuv420p) in MP4, or a GIF with a
// palette made for the clip (palettegen + paletteuse in one filter graph). pitchlab draws
// every pixel's content itself; the tools only rasterise and encode.
//
// Time: a clip covers match time [from, to] (s, as the replay's tick times and the
// viewer's clock count it) played at `speed` times real time, so frame f (0-based) of a
// clip at `fps` frames per second shows match time from + f * speed / fps, drawn from the
// tick TickIndexAtTime picks, and the clip has floor((to - from) / speed * fps) frames
// (at least 1). The frames are rendered in parallel into a temporary folder that is
// removed however the export ends (short of a kill or an uncaught signal); each output is
// encoded into a temporary file in its own folder and renamed only when every output has
// been encoded, so a failure leaves no half-written clip.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/replay.h"

namespace pitchlab {

// The options as the user gave them (unset: the default).
struct ClipOptions {
  std::string mp4, gif;            // output files ("" : none)
  std::optional<double> from;      // match time (s); default 0
  std::optional<double> to;        // match time (s); default the replay's end
  std::optional<double> duration;  // of match time (s), from --from; excludes `to`
  std::optional<int> fps;          // default kMp4Fps for --mp4, kGifFps for --gif
  std::optional<int> width;        // (px), default kClipWidth
  std::optional<double> speed;     // playback speed, default 1
};

inline constexpr int kMp4Fps = 25;
inline constexpr int kGifFps = 12;
inline constexpr int kClipWidth = 800;
inline constexpr int kMinClipWidth = 160, kMaxClipWidth = 3840;  // (px, even)
inline constexpr int kMaxClipFps = 60;
inline constexpr double kMinClipSpeed = 0.05, kMaxClipSpeed = 64.0;

enum class ClipFormat { kMp4, kGif };

// One output of a checked plan.
struct ClipOutput {
  ClipFormat format;
  std::string path;
  int fps;
  std::size_t frames;
};

// The options checked against the replay: every value in range, ready to run.
struct ClipPlan {
  double from = 0.0, to = 0.0, speed = 1.0;  // match time (s); times real time
  int width = kClipWidth;
  std::vector<ClipOutput> outputs;  // mp4 first, then gif
};

// The number of frames and the match time of frame `f` of a clip (see the header).
std::size_t ClipFrameCount(double from, double to, double speed, int fps);
double ClipFrameTime(double from, double speed, int fps, std::size_t f);

// Checks `o` against `replay`; throws std::invalid_argument naming the option, the value,
// what is wrong and what is allowed (e.g. "--from 400: beyond the end of the replay
// (300.00 s of match time); allowed: 0 <= --from < 300.00"). Also checks that each output
// file's folder exists and that it is not a folder itself. Writes nothing.
ClipPlan PlanClip(const Replay& replay, const ClipOptions& o);

// The tools an export needs, found on PATH.
struct ClipTools {
  std::string ffmpeg, rsvg_convert;
};
// Throws std::runtime_error naming each missing tool and its Debian package ("ffmpeg not
// found on PATH: install Debian's ffmpeg (apt-get install ffmpeg) to export clips; the
// HTML viewer needs nothing").
ClipTools FindClipTools();

// Renders and encodes every output of `plan`; progress lines go to `progress`. Returns
// the paths written, in plan order. Throws std::runtime_error naming the output and the
// tool's last message when a tool fails; nothing is left under an output's name then
// (an existing file there is kept as it was).
std::vector<std::string> ExportClips(const Replay& replay, const ClipPlan& plan,
                                     const ClipTools& tools, std::ostream& progress);

}  // namespace pitchlab
