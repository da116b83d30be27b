// A 64-bit running hash of exact values (the bit patterns of doubles, not their
// rounded text), used for the match hash that determinism tests compare.
#pragma once

#include <bit>
#include <cstdint>

#include "base/rng.h"

namespace pitchlab {

class StateHash {
 public:
  void Add(std::uint64_t v) { h_ = Mix64(h_ ^ v) + 0x9E3779B97F4A7C15ull * ++n_; }
  void Add(double v) { Add(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }
  void Add(int v) { Add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
  std::uint64_t n_ = 0;
};

}  // namespace pitchlab
