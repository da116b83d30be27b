// What `pitchlab replay` and `pitchlab view` do with a replay file before using it.
#pragma once

#include <string>

#include "engine/replay.h"

namespace pitchlab {

// ReadReplay(path) (which checks the CRC-32 of a version-2 file); with `verify`, the
// match is also played again from the header (Resimulate) and must agree tick for tick
// and in its match hash, else std::runtime_error says where they first differ. A
// version-1 file (no checksum) is refused without `verify`: nothing shows whether it
// was damaged. A passed verification is reported on stderr.
Replay ReadCheckedReplay(const std::string& path, bool verify);

}  // namespace pitchlab
