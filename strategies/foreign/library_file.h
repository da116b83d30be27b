// The library file a `simurosot` spec names, checked when the spec is resolved: that it
// exists, its absolute path, and a hash of its bytes (which goes into the resolved spec,
// so a run made with one file refuses to resume with another).
#pragma once

#include <string>

namespace pitchlab::simurosot {

// `lib` made absolute (a bare name means the current directory, not the loader's search
// path; a spec's lib= is joined to its base folder first: PathInBase, base/paths.h).
// Throws std::invalid_argument naming it when it is empty, missing or not a file;
// `what` prefixes the message.
std::string LibraryPath(const std::string& lib, const std::string& what);

// "fnv1a64:" and 16 hex digits: FNV-1a 64 (base/fnv1a.h) of the file's bytes.
// Throws std::runtime_error when it cannot be read.
std::string LibraryContentHash(const std::string& path);

}  // namespace pitchlab::simurosot
