#include "viewer/clip_export.h"

#include <fmt/format.h>
#include <stdlib.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "experiments/report/external_tool.h"
#include "experiments/report/png_export.h"
#include "viewer/clip_frame.h"
#include "viewer/viewer_page.h"

namespace fs = std::filesystem;

namespace pitchlab {
namespace {

[[noreturn]] void Bad(const std::string& option, const std::string& value,
                      const std::string& what, const std::string& allowed) {
  throw std::invalid_argument(
      fmt::format("{} {}: {}; allowed: {}", option, value, what, allowed));
}

std::string Num(double v) { return fmt::format("{:g}", v); }

void CheckOutputPath(const std::string& option, const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (p.filename().empty() || fs::is_directory(p, ec)) {
    Bad(option, "'" + path + "'", "is a folder", "a file name, e.g. clip.mp4");
  }
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) {
    Bad(option, "'" + path + "'", "its folder '" + dir.string() + "' does not exist",
        "a file in an existing folder");
  }
}

// A folder under the system's temporary folder, removed with everything in it when this
// goes out of scope (also when an exception passes).
class TempFolder {
 public:
  TempFolder() {
    std::string templ = (fs::temp_directory_path() / "pitchlab-clip-XXXXXX").string();
    if (mkdtemp(templ.data()) == nullptr) {
      throw std::runtime_error(
          "cannot create a temporary folder for the clip frames in '" +
          fs::temp_directory_path().string() + "'");
    }
    path_ = templ;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The last few lines of a tool's stderr, for an error message.
std::string Tail(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string out;
  const std::size_t first = lines.size() > 4 ? lines.size() - 4 : 0;
  for (std::size_t i = first; i < lines.size(); ++i) out += "\n  " + lines[i];
  return out;
}

// Renders frames 0..n-1 at `fps` into `dir` as f000000.png, ...; throws on the first
// failure (by frame number).
void RenderFrames(const Replay& replay, const ViewerScene& scene,
                  const ClipLayout& layout, const ClipPlan& plan, int fps, std::size_t n,
                  const ClipTools& tools, const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<std::string> errors(n);
  std::atomic<bool> failed{false};
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t f) {
    if (failed.load(std::memory_order_relaxed)) return;
    const std::size_t row =
        TickIndexAtTime(replay, ClipFrameTime(plan.from, plan.speed, fps, f));
    const std::string stem = (dir / fmt::format("f{:06}", f)).string();
    {
      std::ofstream svg(stem + ".svg", std::ios::binary);
      svg << ClipFrameSvg(replay, scene, layout, row);
      if (!svg.flush()) errors[f] = "cannot write '" + stem + ".svg'";
    }
    if (errors[f].empty())
      errors[f] = SvgToPng(tools.rsvg_convert, stem + ".svg", stem + ".png");
    std::error_code ec;
    fs::remove(stem + ".svg", ec);
    if (!errors[f].empty()) failed = true;
  });
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error("cannot render a clip frame: " + e);
  }
}

std::vector<std::string> EncoderArgs(const ClipTools& tools, const ClipOutput& out,
                                     const fs::path& frames, const std::string& target) {
  std::vector<std::string> args = {
      tools.ffmpeg,    "-nostdin", "-hide_banner", "-loglevel",
      "error",         "-y",       "-framerate",   std::to_string(out.fps),
      "-start_number", "0",        "-i",           (frames / "f%06d.png").string()};
  if (out.format == ClipFormat::kMp4) {
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20",
                             "-movflags", "+faststart", "-fflags", "+bitexact",
                             "-map_metadata", "-1", "-f", "mp4", target});
  } else {
    // One graph, two passes over the frames: a palette made for this clip, then used.
    args.insert(args.end(), {"-filter_complex",
                             "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];"
                             "[b][p]paletteuse=dither=sierra2_4a",
                             "-loop", "0", "-fflags", "+bitexact", "-f", "gif", target});
  }
  return args;
}

}  // namespace

std::size_t ClipFrameCount(double from, double to, double speed, int fps) {
  const double n = std::floor((to - from) / speed * fps + 1e-9);
  return n < 1 ? 1 : static_cast<std::size_t>(n);
}

double ClipFrameTime(double from, double speed, int fps, std::size_t f) {
  return from + static_cast<double>(f) * speed / fps;
}

ClipPlan PlanClip(const Replay& replay, const ClipOptions& o) {
  if (o.mp4.empty() && o.gif.empty()) {
    throw std::invalid_argument(
        "--from, --to, --duration, --fps, --width and --speed shape a clip: give "
        "--mp4 FILE and/or --gif FILE");
  }
  if (replay.ticks.empty()) {
    throw std::invalid_argument(
        "the replay has no ticks: there is nothing to make a clip of");
  }
  const double end = replay.ticks.back().time;
  const std::string end_text = fmt::format("{:.2f}", end);
  ClipPlan plan;
  if (o.from) {
    const double v = *o.from;
    if (!std::isfinite(v) || v < 0) {
      Bad("--from", Num(v), "not a time in the match", "0 <= --from < " + end_text);
    }
    if (v >= end) {
      Bad("--from", Num(v),
          "beyond the end of the replay (" + end_text + " s of match time)",
          "0 <= --from < " + end_text);
    }
    plan.from = v;
  }
  if (o.to && o.duration) {
    throw std::invalid_argument(
        "--to and --duration both say where the clip ends: give one");
  }
  plan.to = end;
  if (o.to) {
    const double v = *o.to;
    if (!std::isfinite(v) || v <= plan.from || v > end) {
      Bad("--to", Num(v),
          v > end ? "beyond the end of the replay (" + end_text + " s of match time)"
                  : "not after --from (" + Num(plan.from) + " s)",
          fmt::format("{} < --to <= {}", Num(plan.from), end_text));
    }
    plan.to = v;
  }
  if (o.duration) {
    const double v = *o.duration;
    if (!std::isfinite(v) || v <= 0) {
      Bad("--duration", Num(v), "not a positive length of match time",
          fmt::format("0 < --duration <= {:.2f} (from --from to the end)",
                      end - plan.from));
    }
    if (plan.from + v > end + 1e-9) {
      Bad("--duration", Num(v),
          fmt::format("--from {} + {} s goes beyond the end of the replay ({} s)",
                      Num(plan.from), Num(v), end_text),
          fmt::format("0 < --duration <= {:.2f}", end - plan.from));
    }
    plan.to = std::min(end, plan.from + v);
  }
  if (o.speed) {
    const double v = *o.speed;
    if (!std::isfinite(v) || v < kMinClipSpeed || v > kMaxClipSpeed) {
      Bad("--speed", Num(v), "out of range",
          fmt::format("{} to {} (times real time; 1: as played)", Num(kMinClipSpeed),
                      Num(kMaxClipSpeed)));
    }
    plan.speed = v;
  }
  if (o.width) {
    const int v = *o.width;
    if (v < kMinClipWidth || v > kMaxClipWidth || v % 2 != 0) {
      Bad("--width", std::to_string(v),
          v % 2 != 0 ? "odd (H.264 in yuv420p needs even sides)" : "out of range",
          fmt::format("an even number of pixels from {} to {}", kMinClipWidth,
                      kMaxClipWidth));
    }
    plan.width = v;
  }
  if (o.fps && (*o.fps < 1 || *o.fps > kMaxClipFps)) {
    Bad("--fps", std::to_string(*o.fps), "out of range",
        fmt::format("1 to {} frames per second", kMaxClipFps));
  }
  std::error_code ec_mp4, ec_gif;
  if (!o.mp4.empty() && !o.gif.empty() &&
      (o.mp4 == o.gif ||
       fs::weakly_canonical(o.mp4, ec_mp4) == fs::weakly_canonical(o.gif, ec_gif))) {
    Bad("--gif", "'" + o.gif + "'", "the same file as --mp4", "two different files");
  }
  if (!o.mp4.empty()) {
    CheckOutputPath("--mp4", o.mp4);
    const int fps = o.fps.value_or(kMp4Fps);
    plan.outputs.push_back({ClipFormat::kMp4, o.mp4, fps,
                            ClipFrameCount(plan.from, plan.to, plan.speed, fps)});
  }
  if (!o.gif.empty()) {
    CheckOutputPath("--gif", o.gif);
    const int fps = o.fps.value_or(kGifFps);
    plan.outputs.push_back({ClipFormat::kGif, o.gif, fps,
                            ClipFrameCount(plan.from, plan.to, plan.speed, fps)});
  }
  return plan;
}

ClipTools FindClipTools() {
  ClipTools tools{FindOnPath("ffmpeg"), FindRsvgConvert()};
  std::string missing;
  if (tools.ffmpeg.empty()) {
    missing +=
        "ffmpeg not found on PATH: install Debian's ffmpeg (apt-get install ffmpeg) to "
        "export clips; the HTML viewer needs nothing";
  }
  if (tools.rsvg_convert.empty()) {
    if (!missing.empty()) missing += "\n";
    missing +=
        "rsvg-convert not found on PATH: install Debian's librsvg2-bin (apt-get install "
        "librsvg2-bin) to export clips; the HTML viewer needs nothing";
  }
  if (!missing.empty()) throw std::runtime_error(missing);
  return tools;
}

std::vector<std::string> ExportClips(const Replay& replay, const ClipPlan& plan,
                                     const ClipTools& tools, std::ostream& progress) {
  const ViewerScene scene = SceneFromReplayHeader(replay.header);
  const ClipLayout layout = MakeClipLayout(scene, plan.width);
  const TempFolder tmp;
  // Each output's encoded temporary, renamed over its path once all are encoded.
  std::vector<std::string> encoded;
  struct Cleanup {
    std::vector<std::string>* files;
    ~Cleanup() {
      std::error_code ec;
      for (const std::string& f : *files) fs::remove(f, ec);
    }
  } cleanup{&encoded};
  std::map<int, fs::path> rendered;  // fps -> its frames' folder
  for (const ClipOutput& out : plan.outputs) {
    const std::size_t n = out.frames;
    if (!rendered.contains(out.fps)) {
      const fs::path dir = tmp.path() / fmt::format("fps{}", out.fps);
      progress << fmt::format(
                      "clip: rendering {} frames of {}x{} px at {} fps ({:.2f}-{:.2f} s, "
                      "{}x)\n",
                      n, layout.width, layout.height, out.fps, plan.from, plan.to,
                      Num(plan.speed))
               << std::flush;
      RenderFrames(replay, scene, layout, plan, out.fps, n, tools, dir);
      rendered[out.fps] = dir;
    }
    const fs::path target(out.path);
    const fs::path folder =
        target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string part =
        (folder / fmt::format(".{}.tmp-{}", target.filename().string(), getpid()))
            .string();
    encoded.push_back(part);
    progress << "clip: encoding " << out.path << "\n" << std::flush;
    const fs::path log = tmp.path() / "ffmpeg.log";
    const std::string why =
        RunTool(EncoderArgs(tools, out, rendered[out.fps], part), log.string());
    if (!why.empty()) {
      throw std::runtime_error("cannot encode '" + out.path + "': " + why + Tail(log));
    }
  }
  std::vector<std::string> written;
  for (std::size_t i = 0; i < plan.outputs.size(); ++i) {
    std::error_code ec;
    fs::rename(encoded[i], plan.outputs[i].path, ec);
    if (ec) {
      throw std::runtime_error("cannot write '" + plan.outputs[i].path +
                               "': " + ec.message());
    }
    written.push_back(plan.outputs[i].path);
  }
  encoded.clear();
  return written;
}

}  // namespace pitchlab
