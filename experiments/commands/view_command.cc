// `pitchlab view REPLAY`: turns a replay into the self-contained viewer page (one HTML
// file, default REPLAY.html next to the replay) and prints its path; with --serve it
// serves the page on 127.0.0.1 instead and prints the URL. Needs no network.
#include <csignal>
#include <iostream>
#include <memory>

#include "engine/base/text_file.h"
#include "engine/replay.h"
#include "experiments/commands/commands.h"
#include "experiments/commands/replay_checks.h"
#include "experiments/viewer/page_server.h"
#include "experiments/viewer/viewer_page.h"

namespace pitchlab {
namespace {

struct ViewOptions {
  std::string replay;
  std::string out;  // empty: REPLAY.html (when not serving)
  bool serve = false;
  int port = 0;  // 0: any free port
  bool verify = false;
};

// The server being run, for the signal handler; Stop() is async-signal-safe.
PageServer* g_serving = nullptr;
extern "C" void StopServing(int) {
  if (g_serving != nullptr) g_serving->Stop();
}

int RunView(const ViewOptions& o) {
  // Throws naming the file and the defect.
  const Replay replay = ReadCheckedReplay(o.replay, o.verify);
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
                                     "or serve it on localhost (prints the URL)");
  // No CLI::ExistingFile check: ReadReplay's error names the file and says what is wrong.
  cmd->add_option("replay", o->replay, "Replay file written by 'pitchlab match --replay'")
      ->required();
  cmd->add_option("--out", o->out,
                  "Write the page to this file (default: REPLAY.html next to the replay; "
                  "with --serve, only when given)");
  CLI::Option* serve =
      cmd->add_flag("--serve", o->serve,
                    "Serve the page on 127.0.0.1 until interrupted, print the URL");
  cmd->add_flag("--verify", o->verify,
                "First play the match again from the replay's header and check that every "
                "tick and the match hash agree (exit 1 when they do not)");
  cmd->add_option("--port", o->port, "Port for --serve (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->needs(serve);
  return [o] { return RunView(*o); };
}

}  // namespace pitchlab
