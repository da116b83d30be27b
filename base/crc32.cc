#include "base/crc32.h"

#include <fmt/format.h>

namespace pitchlab {

std::string Crc32Hex(std::uint32_t crc) { return fmt::format("{:08x}", crc); }

}  // namespace pitchlab
