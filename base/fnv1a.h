// FNV-1a, 64 bits: a fast, non-cryptographic hash of bytes, for telling whether a file
// or a text changed (not for security: anyone can make two inputs with one hash).
#pragma once

#include <cstdint>
#include <string_view>

namespace pitchlab {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ull;

// Folds `bytes` into `h` (start from kFnv1a64Offset), so a long input can be hashed in
// pieces.
inline std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1a64Prime;
  }
  return h;
}

}  // namespace pitchlab
