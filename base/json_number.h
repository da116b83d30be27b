// The JSON convention for numbers that may not be finite (an interval with one sample,
// a perfect score's Elo): null, never a string and never a bare inf/nan.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace pitchlab {

inline nlohmann::ordered_json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace pitchlab
