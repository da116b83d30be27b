// pitchlab-team-host: runs one team's SimuroSot library for one game in a process of its
// own, so that a library that crashes, exits, throws or hangs ends only this process,
// and so that each team has its own copy of the library's globals. pitchlab starts it;
// what it is told and answers is strategies/foreign/host_protocol.h.
//
// Built as its own small executable beside `pitchlab`
// (strategies/foreign/CMakeLists.txt), linked with nothing of pitchlab but
// library_entry.cc and the headers (handoff.h is header-only), so its memory limit is
// spent on the library, not on pitchlab.
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "strategies/foreign/handoff.h"
#include "strategies/foreign/host_protocol.h"
#include "strategies/foreign/library_entry.h"

namespace {

namespace host = pitchlab::simurosot::host;

void SetMessage(host::Block* block, const std::string& text) {
  std::snprintf(block->message, host::kMessageSize, "%s", text.c_str());
}

void Limit(int resource, rlim_t value) {
  const rlimit limit{value, value};
  setrlimit(resource, &limit);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr,
                 "usage: pitchlab-team-host LIBRARY WORK_DIR MEMORY_LIMIT_MB PARENT_PID\n"
                 "(started by pitchlab; see strategies/foreign/host_protocol.h)\n");
    return 2;
  }
  const char* library = argv[1];
  const long long memory_mb = std::atoll(argv[3]);
  const pid_t parent = static_cast<pid_t>(std::atoll(argv[4]));
  Limit(RLIMIT_CORE, 0);  // a crashing library leaves no core file behind
#if !defined(__SANITIZE_ADDRESS__)
  if (memory_mb > 0) Limit(RLIMIT_AS, static_cast<rlim_t>(memory_mb) << 20);
#else
  (void)memory_mb;  // AddressSanitizer reserves terabytes of address space: no limit
#endif
  close_range(host::kSocketFd + 1, ~0U, 0);
  // The parent may die without closing the socket first (kill -9 while the library
  // loops): then nothing is left to wait for.
  std::thread([parent] {
    while (getppid() == parent)
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    _exit(1);
  }).detach();

  void* mapped = mmap(nullptr, sizeof(host::Shared), PROT_READ | PROT_WRITE, MAP_SHARED,
                      host::kBlockFd, 0);
  if (mapped == MAP_FAILED) return 3;
  // The parent constructed it (child_library.cc) before starting this process.
  auto* shared = static_cast<host::Shared*>(mapped);
  host::Handoff& handoff = shared->handoff;
  host::Block* block = &shared->block;
  if (block->magic != host::kMagic) return 4;

  pitchlab::simurosot::LibraryEntry lib;
  std::string load_error;
  if (chdir(argv[2]) != 0) {
    load_error = std::string("cannot enter the team's scratch folder '") + argv[2] +
                 "': " + std::strerror(errno);
  } else {
    load_error = pitchlab::simurosot::OpenLibrary(library, library, &lib);
  }
  host::Spinner spinner;  // for the calls
  for (std::uint32_t served = 0;; ++served) {
    // No deadline: the parent's time between calls is its own. Ends when the parent
    // closes its end of the socket (or dies).
    if (host::WaitFor(handoff.call, handoff.host_sleeping, served + 1,
                      std::chrono::steady_clock::time_point::max(), host::kHostSlice,
                      host::kSocketFd, spinner) != host::WaitResult::kReady) {
      break;
    }
    const unsigned char command = handoff.command;
    if (command == host::kQuit) break;
    unsigned char status = host::kOk;
    if (!load_error.empty()) {
      SetMessage(block, load_error);
      status = host::kLoadFailed;
    } else {
      status = pitchlab::simurosot::ServeCommand(command, lib, block);
    }
    handoff.status = status;
    host::Publish(handoff.answer, handoff.parent_sleeping, served + 1);
  }
  return 0;
}
