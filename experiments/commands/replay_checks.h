// What `pitchlab replay` and `pitchlab view` do with a replay file before using it.
#pragma once

#include <string>

#include "engine/replay.h"

namespace pitchlab {

// ReadReplay(path), with a warning on stderr for a version-1 file (no checksum); with
// `verify`, the match is also played again from the header (Resimulate) and must agree
// tick for tick and in its match hash, else std::runtime_error says where they first
// differ. A passed verification is reported on stderr.
Replay ReadCheckedReplay(const std::string& path, bool verify);

}  // namespace pitchlab
