// `pitchlab view REPLAY`: turns a replay into the self-contained viewer page (one HTML
// file, default REPLAY.html next to the replay) and prints its path; with --serve it
// serves the page on 127.0.0.1 instead and prints the URL. Needs no network.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "engine/replay.h"
#include "experiments/commands/commands.h"
#include "experiments/viewer/page_server.h"
#include "experiments/viewer/viewer_page.h"

namespace pitchlab {
namespace {

struct ViewOptions {
  std::string replay;
  std::string out;  // empty: REPLAY.html (when not serving)
  bool serve = false;
  int port = 0;  // 0: any free port
};

// Written to `path + ".tmp"` then renamed, so a failed write never leaves half a page.
void WritePage(const std::string& page, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << page;
    out.flush();
    if (!out) throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

// The server being run, for the signal handler; Stop() is async-signal-safe.
PageServer* g_serving = nullptr;
extern "C" void StopServing(int) {
  if (g_serving != nullptr) g_serving->Stop();
}

int RunView(const ViewOptions& o) {
  const Replay replay = ReadReplay(o.replay);  // throws naming the file and the defect
  const std::string page = ViewerHtml(replay);
  if (!o.serve || !o.out.empty()) {
    const std::string path = o.out.empty() ? o.replay + ".html" : o.out;
    WritePage(page, path);
    std::cout << path << "\n";
  }
  if (!o.serve) return 0;
  PageServer server(page, o.port);
  std::cout << server.Url() << std::endl;  // flushed: scripts wait for this line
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
  cmd->add_option("--port", o->port, "Port for --serve (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->needs(serve);
  return [o] { return RunView(*o); };
}

}  // namespace pitchlab
