// What the two strategies played by a foreign library -- `simurosot(lib=...)` and
// `plugin(lib=...)` -- share: the parameters naming the file and how it is isolated,
// their checks when a spec is resolved, and the library's own parameter table and
// labels, read from the library (library_description.h) when the spec is resolved, so
// that its parameters are validated, listed, tuned and swept like a built-in team's.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "strategies/core/registry.h"
#include "strategies/foreign/library_description.h"
#include "strategies/foreign/team_library.h"

namespace pitchlab::simurosot {

// lib, lib_hash (the file, as written: read from the spec's base folder, registry.h;
// and its content hash).
const ParamTable& LibraryFileParams();
// isolate, call_timeout, memory_limit (strategies/foreign/simurosot/README.md,
// Isolation).
const ParamTable& IsolationParams();

// The options of an instance, from the values of those parameters (`owner` prefixes
// messages). Throws std::invalid_argument for a bad isolate or lib.
LibraryOptions ReadLibraryOptions(const ParamValues& values, const std::string& owner);
bool ReadInProcess(const ParamValues& values, const std::string& owner);

// The resolve-time checks (the file exists, read from def.base_dir; the host is
// installed when needed) and `lib_hash`: a spec that pins a hash must match the file as
// it is now.
void DeriveLibraryFile(StrategyDef& def, const std::string& owner);

// Asks a private instance of the library (in a child process unless `in_process`) for
// its description. Throws TeamFailure when it cannot be loaded or fails, and
// std::invalid_argument naming the file when what it says is malformed.
LibraryDescription DescribeLibrary(const std::string& path, bool in_process);

// The spec that plays the library file `lib`: "plugin(lib=PATH)" or
// "simurosot(lib=PATH)", whichever kind it is (`pitchlab strategies --lib`, `check`).
std::string SpecForLibrary(const std::string& lib);

using LibraryTeamFactory = std::function<std::unique_ptr<Strategy>(
    const ParamValues&, std::shared_ptr<const LibraryDescription>)>;

// The StrategyInfo for the library a spec names (`lib=`, read from `base_dir`, the
// spec's base folder): `base` with its table
// followed by the library's own parameters and a factory that hands the teams the
// description; nullptr when the spec names no library (the base's checks then say
// what is missing) or one that cannot be loaded (its teams forfeit at tick 0). `expected`
// is the kind `base` plays: a library of the other kind is refused with a message saying
// which strategy plays it.
std::shared_ptr<const StrategyInfo> SpecialiseForLibrary(const StrategyInfo& base,
                                                         const Spec& spec,
                                                         const std::string& base_dir,
                                                         LibraryKind expected,
                                                         LibraryTeamFactory make);

// A fresh instance of the library with the library's own parameters of `values` set
// and Create called. Throws TeamFailure as the library's calls do.
std::unique_ptr<TeamLibrary> StartLibrary(const LibraryOptions& options, bool in_process,
                                          const LibraryDescription& description,
                                          const ParamValues& values);

}  // namespace pitchlab::simurosot
