// What pitchlab and pitchlab-team-host (team_host_main.cc), the helper process that runs
// one team's SimuroSot library for one game, say to each other (the parent's side:
// child_library.cc).
//
// The host is started (posix_spawn) as
//   pitchlab-team-host LIBRARY WORK_DIR MEMORY_LIMIT_MB PARENT_PID
// with fd 3 a shared-memory block holding a Shared (below: the Handoff, then the Block)
// and fd 4 its end of a SOCK_SEQPACKET socket pair; fds 0 and 1 are /dev/null and fd 2
// is WORK_DIR/stderr.txt. It limits its address space to MEMORY_LIMIT_MB megabytes (0:
// no limit), allows no core dump, closes every other inherited fd, changes into
// WORK_DIR, maps the block, loads LIBRARY (dlopen RTLD_NOW | RTLD_LOCAL, then the three
// entry points) and serves calls (library_entry.h, the same code as isolate=none). One
// block per host: nothing is shared between teams.
//
// A call, through shared memory only (strategies/foreign/handoff.h):
//   1. pitchlab writes the call's input into the Block (the Environment, a plugin's
//      view, values or seed) and the Command into Handoff::command, then publishes the
//      call: Handoff::call = n, the call's sequence number (1, 2, ...), stored
//      seq_cst (a release: everything written before it is visible to whoever reads n
//      with acquire); then, if Handoff::host_sleeping is set, FUTEX_WAKE on `call`.
//   2. The host waits until it reads `call` == n (acquire), serves the command, writes
//      the result into the Block (a message when it is not kOk) and the Status into
//      Handoff::status, then publishes the answer the same way: Handoff::answer = n
//      (seq_cst), and FUTEX_WAKE on `answer` if Handoff::parent_sleeping is set.
//   3. pitchlab waits until it reads `answer` == n (acquire) and reads the Status and
//      the result.
// A waiter first spins, a bounded and adaptive number of iterations with a pause
// instruction (the peer usually answers within microseconds; the spin shrinks towards
// a microsecond when the peer keeps being slow, so that a long library call does not
// burn a core), then sets its `*_sleeping` word to 1 (seq_cst), reads the word it waits
// on again (seq_cst) and, if it still has not changed, FUTEX_WAIT's on it (shared, not
// _PRIVATE: the memory is shared by two processes). Setting the flag before the last
// read and the publisher's reading the flag after its store, both seq_cst, make sure
// one of them sees the other: either the waiter sees the new value, or the publisher
// sees the flag and wakes it (and FUTEX_WAIT itself returns at once when the word no
// longer holds the value it was given). The publisher skips the system call when the
// waiter is spinning, which is the usual case.
//
// The socket carries no data: it is the liveness channel. A waiter sleeps in bounded
// slices (FUTEX_WAIT with a timeout) and between slices polls its end of the socket;
// hang-up (or end of file) means the other process is gone, because its end closes
// when it dies, however it dies -- which no futex can tell. So pitchlab notices a
// crashed, killed or exited host within a slice (kParentSlice) even while the library
// would still be inside a call, and its time limit per call is a deadline on the
// monotonic clock that ends the wait. The host notices a parent that ended without a
// word within kHostSlice (and a watchdog thread ends it when its parent dies, even
// while the library loops). pitchlab ends a host by sending it kQuit (a call with no
// answer) and closing the socket; a host that does not end is killed.
// Why slices: no futex is woken when a process dies (a robust futex is, but only a word
// holding the dying thread's id, and glibc owns the robust list), and nothing waits on
// a futex and a descriptor at once. The slices cost nothing while the peer answers
// (its publish wakes the waiter), and a library that thinks for long costs the waiting
// pitchlab one wake-up and one poll per slice. The library's own process can scribble
// over the block: pitchlab takes only the answer numbered n for call n, and a Status
// other than the three below as nonsense (a forfeit).
//
// A library that crashes, exits or hangs takes only its host down; the parent sees the
// socket close (or its time limit pass) and reports the forfeit.
#pragma once

#include <atomic>
#include <chrono>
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
// kQuit: the host returns (exit 0); no answer.
enum Command : unsigned char {
  kDescribe = 'd',
  kCreate = 'C',
  kStrategy = 'S',
  kReset = 'R',
  kDecide = 'P',
  kDestroy = 'D',
  kQuit = 'Q'
};
enum Status : unsigned char {
  kOk = 'k',
  kLoadFailed = 'L',  // the library could not be loaded (message: why)
  kThrew = 'T',       // the entry point threw a C++ exception (message: what)
};

inline constexpr int kBlockFd = 3;
inline constexpr int kSocketFd = 4;
inline constexpr std::uint32_t kMagic = 0x32485450;  // "PTH2"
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

// How long a waiter sleeps at most before it looks at the socket (see above).
inline constexpr std::chrono::milliseconds kParentSlice{2};
inline constexpr std::chrono::milliseconds kHostSlice{10};

static_assert(std::atomic<std::uint32_t>::is_always_lock_free,
              "the handoff needs address-free 32-bit atomics in shared memory");

// The two directions on cache lines of their own, so that a spinning reader of one
// does not slow the writer of the other.
struct Handoff {
  alignas(64) std::atomic<std::uint32_t> call{0};  // pitchlab -> host
  std::atomic<std::uint32_t> host_sleeping{0};
  unsigned char command = 0;                         // a Command, written before `call`
  alignas(64) std::atomic<std::uint32_t> answer{0};  // host -> pitchlab
  std::atomic<std::uint32_t> parent_sleeping{0};
  unsigned char status = 0;  // a Status, written before `answer`
};

// What the shared-memory block holds.
struct Shared {
  Handoff handoff;
  Block block;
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
    case kQuit:
      return "Quit";
    default:
      return "Destroy";
  }
}

}  // namespace pitchlab::simurosot::host
