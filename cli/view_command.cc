// `pitchlab view REPLAY`: turns a replay into the self-contained viewer page (one HTML
// file, default REPLAY.html next to the replay) and prints its path; with --serve it
// serves the page on 127.0.0.1 instead and prints the URL. Needs no network. With --mp4
// and/or --gif it exports clips instead (viewer/clip_export.h; needs Debian's
// ffmpeg and rsvg-convert) and prints their paths; the page too only with --out/--serve.
#include <fmt/format.h>

#include <csignal>
#include <iostream>
#include <memory>

#include "base/text_file.h"
#include "cli/commands.h"
#include "engine/replay.h"
#include "experiments/run/replays/checked_replay.h"
#include "viewer/clip_export.h"
#include "viewer/page_server.h"
#include "viewer/viewer_page.h"

namespace pitchlab {
namespace {

struct ViewOptions {
  std::string replay;
  std::string out;  // empty: REPLAY.html (when not serving)
  bool serve = false;
  int port = 0;  // 0: any free port
  bool verify = false;
  ClipOptions clip;
  bool clip_shaped = false;  // any of --from/--to/--duration/--fps/--width/--speed given
};

// The server being run, for the signal handler; Stop() is async-signal-safe.
PageServer* g_serving = nullptr;
extern "C" void StopServing(int) {
  if (g_serving != nullptr) g_serving->Stop();
}

int RunView(const ViewOptions& o) {
  // Throws naming the file and the defect.
  const Replay replay = ReadCheckedReplay(o.replay, o.verify);
  const bool clips = !o.clip.mp4.empty() || !o.clip.gif.empty();
  if (clips || o.clip_shaped) {
    // Everything is checked (options, then the tools) before anything is written.
    const ClipPlan plan = PlanClip(replay, o.clip);
    const ClipTools tools = FindClipTools();
    for (const std::string& path : ExportClips(replay, plan, tools, std::cerr)) {
      std::cout << path << "\n";
    }
    FlushStandardOutput();
    if (!o.serve && o.out.empty()) return 0;
  }
  const std::string page = ViewerHtml(replay);
  if (!o.serve || !o.out.empty()) {
    const std::string path = o.out.empty() ? o.replay + ".html" : o.out;
    // Atomic: a failed write never leaves half a page; --out /dev/null is written into.
    WriteFileAtomically(path, page, WriteTarget::kAlsoDevice);
    std::cout << path << "\n";
  }
  if (!o.serve) return 0;
  PageServer server(page, o.port);
  std::cout << server.Url() << "\n";
  FlushStandardOutput();  // scripts wait for this line; nobody reading it: stop
  std::cerr << "serving " << o.replay << " on " << server.Url()
            << " (127.0.0.1 only); Ctrl-C to stop\n";
  g_serving = &server;
  std::signal(SIGINT, StopServing);
  std::signal(SIGTERM, StopServing);
  server.Serve();
  g_serving = nullptr;
  return 0;
}

}  // namespace

CommandRunner AddViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view",
                                     "Watch a replay in the browser: write a "
                                     "self-contained HTML page (prints its path), "
                                     "or serve it on localhost (prints the URL); or "
                                     "export MP4/GIF clips (--mp4, --gif)");
  // No CLI::ExistingFile check: ReadReplay's error names the file and says what is wrong.
  cmd->add_option("replay", o->replay, "Replay file written by 'pitchlab match --replay'")
      ->required();
  cmd->add_option("--out", o->out,
                  "Write the page to this file (default: REPLAY.html next to the replay; "
                  "with --serve, only when given)");
  CLI::Option* serve =
      cmd->add_flag("--serve", o->serve,
                    "Serve the page on 127.0.0.1 until interrupted, print the URL");
  cmd->add_flag(
      "--verify", o->verify,
      "First play the match again from the replay's header and check that every "
      "tick and the match hash agree (exit 1 when they do not)");
  cmd->add_option("--port", o->port, "Port for --serve (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->needs(serve);

  // Clips. The values are checked against the replay (PlanClip), not here, so that every
  // message can say what the replay allows.
  const std::string clip_group = "Clips (need Debian's ffmpeg and librsvg2-bin)";
  cmd->add_option("--mp4", o->clip.mp4,
                  "Export a clip as MP4 (H.264) to this file instead of writing the page")
      ->group(clip_group);
  cmd->add_option("--gif", o->clip.gif,
                  "Export a clip as an animated GIF to this file (with --mp4: both)")
      ->group(clip_group);
  std::vector<CLI::Option*> shaping = {
      cmd->add_option("--from", o->clip.from,
                      "Clip start, in seconds of match time (default 0)"),
      cmd->add_option(
          "--to", o->clip.to,
          "Clip end, in seconds of match time (default: the end of the replay)"),
      cmd->add_option(
          "--duration", o->clip.duration,
          "Clip length in seconds of match time, from --from (instead of --to)"),
      cmd->add_option(
          "--fps", o->clip.fps,
          fmt::format("Frames per second of the clip, 1 to {} (default {} for "
                      "--mp4, {} for --gif)",
                      kMaxClipFps, kMp4Fps, kGifFps)),
      cmd->add_option("--width", o->clip.width,
                      fmt::format("Clip width in pixels, even, {} to {} (default {}; the "
                                  "height follows the field)",
                                  kMinClipWidth, kMaxClipWidth, kClipWidth)),
      cmd->add_option("--speed", o->clip.speed,
                      "Playback speed, times real time (default 1; 2: twice as fast)")};
  for (CLI::Option* opt : shaping) opt->group(clip_group);
  cmd->callback([o, shaping] {
    for (const CLI::Option* opt : shaping) o->clip_shaped |= opt->count() > 0;
  });
  return [o] { return RunView(*o); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("view", 50, AddViewCommand);
}  // namespace

}  // namespace pitchlab
