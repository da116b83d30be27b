// One team's private instance of a foreign team library -- a SimuroSot library
// (strategies/foreign/simurosot/sdk/simurosot_api.h) or a native C++ plugin (strategies/
// plugin_abi.h): the block its calls read and write (host_protocol.h) and the calls.
// Every instance has its own copy of the library -- its own globals and statics --
// whatever the number of teams made from one file or of threads, so a team plays the
// same whether it is alone, meets a team of the same file, or plays beside other games.
//
// Two ways to run it (the `isolate` parameter of `simurosot`):
//   StartInChild  (isolate=process, the default) a pitchlab-team-host process of its own
//                 (host_protocol.h), the Environment in shared memory. A crash, an
//                 exit, an exception, a call over its time limit or a load error ends
//                 only that process and throws TeamFailure; the library works in its
//                 own scratch folder (strategies/foreign/scratch_dir.h) within a memory
//                 limit.
//   LoadInProcess (isolate=none) a private copy of the file, dlopen'ed into pitchlab: no
//                 process switch per call, but a crash, exit() or endless loop ends or
//                 hangs the whole run, there is no time or memory limit, and every team
//                 shares pitchlab's working directory. Only exceptions and load errors
//                 become TeamFailure. For libraries one trusts.
// Both give the same games for a library that is deterministic for a given seed.
//
// Every TeamFailure message says which call failed and how, e.g.
//   "Strategy: killed by signal SIGSEGV (Segmentation fault)"
//   "Strategy: no answer within 1 s (time limit; the library was stopped)"
//   "cannot load the library '/x/team.so': dlopen: ... invalid ELF header"
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/team.h"
#include "strategies/foreign/host_protocol.h"

namespace pitchlab::simurosot {

struct LibraryOptions {
  std::string path;                     // the library file (absolute)
  double call_timeout = 1.0;            // (s) per Strategy / Destroy call, child only
  std::int64_t memory_limit_mb = 1024;  // (MB) address space of the child; 0: none
};

// How long loading the library, describe and Create may take: kCreateAllowance x
// call_timeout (starting a process and loading a large library take longer than a call).
inline constexpr double kCreateAllowance = 10.0;

class TeamLibrary {
 public:
  virtual ~TeamLibrary() = default;
  // What the calls read and write: the Environment (zeroed at first; the same object
  // for every call, as in the simulator), a plugin's view, command, values and seed.
  virtual host::Block& block() = 0;
  Environment& env() { return block().env; }
  // Serves `command` (host_protocol.h); throws TeamFailure when the library fails,
  // and the instance is dead afterwards. Not for kDestroy.
  virtual void Call(host::Command command) = 0;
  // Never throws: a Destroy that fails (after the game's last tick) changes nothing.
  virtual void Destroy() = 0;
};

// Throws TeamFailure when the file cannot be loaded or lacks an entry point.
std::unique_ptr<TeamLibrary> LoadInProcess(const LibraryOptions& options);
// Starts the host. Throws std::runtime_error when pitchlab-team-host cannot be found or
// started (a broken installation, not the team's fault); a library that cannot be
// loaded fails at Create.
std::unique_ptr<TeamLibrary> StartInChild(const LibraryOptions& options);

// The pitchlab-team-host executable: $PITCHLAB_TEAM_HOST when set, else beside the
// running program (/proc/self/exe) or in its parent folder (tests run from a
// subfolder of the build). Throws std::runtime_error saying where it looked.
std::string TeamHostPath();

}  // namespace pitchlab::simurosot
