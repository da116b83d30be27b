// What pitchlab and pitchlab-team-host (team_host_main.cc), the helper process that runs
// one team's SimuroSot library for one game, say to each other (the parent's side:
// child_library.h).
//
// The host is started (posix_spawn) as
//   pitchlab-team-host LIBRARY WORK_DIR MEMORY_LIMIT_MB PARENT_PID
// with fd 3 a shared-memory block holding a Block (below) and fd 4 its end of a
// SOCK_SEQPACKET socket pair; fds 0 and 1 are /dev/null and fd 2 is WORK_DIR/stderr.txt.
// It limits its address space to MEMORY_LIMIT_MB megabytes (0: no limit), allows no
// core dump, closes every other inherited fd, changes into WORK_DIR, maps the block,
// loads LIBRARY (dlopen RTLD_NOW | RTLD_LOCAL, then the three entry points) and serves
// calls: pitchlab writes the call's input into the block (the Environment, a plugin's
// view, values or seed) and sends one byte, a Command; the host serves it
// (library_entry.h, the same code as isolate=none) and answers one byte, a Status,
// with a message in the block when it is not kOk. End of file on the socket
// ends the host (exit 0); so does the parent's death (a watchdog thread notices).
//
// A library that crashes, exits or hangs takes only its host down; the parent sees the
// socket close (or its time limit pass) and reports the forfeit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "strategies/foreign/plugin/plugin_abi.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

namespace pitchlab::simurosot::host {

// kDescribe: the library's description into `text` (library_description.h).
// kCreate: SimuroSot: the values in `text` through SimuroSotSetParam, then Create(env);
//          plugin: a team made from the values in `text`.
// kStrategy: SimuroSot Strategy(env), then its labels into `command` (if it has some).
// kReset, kDecide: a plugin's reset(seed) and decide(view) -> command.
enum Command : unsigned char {
  kDescribe = 'd',
  kCreate = 'C',
  kStrategy = 'S',
  kReset = 'R',
  kDecide = 'P',
  kDestroy = 'D'
};
enum Status : unsigned char {
  kOk = 'k',
  kLoadFailed = 'L',  // the library could not be loaded (message: why)
  kThrew = 'T',       // the entry point threw a C++ exception (message: what)
};

inline constexpr int kBlockFd = 3;
inline constexpr int kSocketFd = 4;
inline constexpr std::uint32_t kMagic = 0x31485450;  // "PTH1"
inline constexpr std::size_t kMessageSize = 1024;
inline constexpr std::size_t kTextSize = 1 << 16;  // a description or a values list

struct Block {
  std::uint32_t magic;
  std::uint32_t reserved;
  char message[kMessageSize];  // NUL-terminated
  Environment env;
  std::uint64_t seed;
  PluginView view;
  TeamCommand command;
  char text[kTextSize];  // NUL-terminated
};

// The call's name in messages ("Strategy: killed by signal SIGSEGV ...").
inline const char* CommandName(unsigned char command) {
  switch (command) {
    case kDescribe:
      return "describe";
    case kCreate:
      return "Create";
    case kStrategy:
      return "Strategy";
    case kReset:
      return "Reset";
    case kDecide:
      return "Decide";
    default:
      return "Destroy";
  }
}

}  // namespace pitchlab::simurosot::host
