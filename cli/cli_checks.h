// Checks of numeric options that CLI11's own do not make: CLI::Range lets NaN through
// (every comparison with NaN is false) and an unsigned option takes "-1" as
// 18446744073709551615 and "010" as octal 8.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "base/number_format.h"

namespace pitchlab {

// A finite number in [lo, hi].
inline CLI::Validator FiniteRange(double lo, double hi) {
  const std::string allowed = "[" + FormatDouble(lo) + ", " + FormatDouble(hi) + "]";
  return CLI::Validator(
      [lo, hi, allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
          return "must be a finite number in " + allowed + ", got '" + text + "'";
        }
        if (v < lo || v > hi) return "must be in " + allowed + ", got " + text;
        return "";
      },
      "NUMBER in " + allowed);
}

// A finite number in (0, hi]: above zero, any size (the config keys' rule for a weight).
inline CLI::Validator PositiveUpTo(double hi) {
  const std::string allowed = "(0, " + FormatDouble(hi) + "]";
  return CLI::Validator(
      [hi, allowed](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
          return "must be a finite number in " + allowed + ", got '" + text + "'";
        }
        if (!(v > 0.0) || v > hi) return "must be in " + allowed + ", got " + text;
        return "";
      },
      "NUMBER in " + allowed);
}

// A non-negative decimal integer that fits in 64 bits (normalised to its plain decimal
// text, so "010" is ten).
inline CLI::Validator UnsignedDecimal() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
        if (text.empty() || ec != std::errc() || ptr != end) {
          return "must be a whole number from 0 to 18446744073709551615, got '" + text +
                 "'";
        }
        text = std::to_string(v);
        return "";
      },
      "UINT");
}

}  // namespace pitchlab
