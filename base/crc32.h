// CRC-32 (IEEE 802.3, the polynomial of zlib, PNG and gzip: reflected 0xEDB88320, initial
// and final XOR 0xFFFFFFFF), the checksum of game-stream records and replay files. It
// is there to catch damage (a torn write, a flipped bit, an edited line), not tampering:
// every burst of up to 32 flipped bits and every odd number of flipped bits is detected.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace pitchlab {

namespace crc32_detail {
constexpr std::array<std::uint32_t, 256> MakeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
inline constexpr std::array<std::uint32_t, 256> kTable = MakeTable();
}  // namespace crc32_detail

// The CRC-32 of `data`; pass a previous result as `crc` to continue over more bytes
// (Crc32(b, Crc32(a)) == Crc32(a + b)). Crc32("123456789") == 0xCBF43926.
constexpr std::uint32_t Crc32(std::string_view data, std::uint32_t crc = 0) {
  crc = ~crc;
  for (const char ch : data) {
    crc =
        crc32_detail::kTable[(crc ^ static_cast<unsigned char>(ch)) & 0xFFu] ^ (crc >> 8);
  }
  return ~crc;
}

// The CRC-32 as 8 lowercase hex digits.
std::string Crc32Hex(std::uint32_t crc);

}  // namespace pitchlab
