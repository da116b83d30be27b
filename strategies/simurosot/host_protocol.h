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
// calls: pitchlab writes the Environment into the block and sends one byte, a Command;
// the host calls that entry point on the block's Environment and answers one byte, a
// Status, with a message in the block when it is not kOk. End of file on the socket
// ends the host (exit 0); so does the parent's death (a watchdog thread notices).
//
// A library that crashes, exits or hangs takes only its host down; the parent sees the
// socket close (or its time limit pass) and reports the forfeit.
#pragma once

#include <cstddef>
#include <cstdint>

#include "strategies/simurosot/sdk/simurosot_api.h"

namespace pitchlab::simurosot::host {

enum Command : unsigned char { kCreate = 'C', kStrategy = 'S', kDestroy = 'D' };
enum Status : unsigned char {
  kOk = 'k',
  kLoadFailed = 'L',  // the library could not be loaded (message: why)
  kThrew = 'T',       // the entry point threw a C++ exception (message: what)
};

inline constexpr int kBlockFd = 3;
inline constexpr int kSocketFd = 4;
inline constexpr std::uint32_t kMagic = 0x31485450;  // "PTH1"
inline constexpr std::size_t kMessageSize = 1024;

struct Block {
  std::uint32_t magic;
  std::uint32_t reserved;
  char message[kMessageSize];  // NUL-terminated
  Environment env;
};

}  // namespace pitchlab::simurosot::host
