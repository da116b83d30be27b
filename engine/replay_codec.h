// Internal to the replay files (engine/replay.cc, engine/replay_jsonl.cc): explicit
// little-endian byte coding and the quantisation of positions, headings, velocities and
// turn rates that the layout in engine/replay.h documents. Not for strategies.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "base/number_format.h"
#include "engine/replay.h"
#include "engine/vec2.h"

namespace pitchlab {

// The header object as a file of `version` stores it (keys listed in engine/replay.h;
// "version" and "record_bytes" are the version's).
nlohmann::json ReplayHeaderToJson(const ReplayHeader& header, std::uint32_t version);

namespace replay_codec {

inline constexpr char kMagic[8] = {'P', 'L', 'R', 'E', 'P', 'L', 'A', 'Y'};
inline constexpr char kTrailerMagic[8] = {'P', 'L', 'R', 'E', 'P', 'E', 'N', 'D'};
inline constexpr std::size_t kPreambleBytes = 16;  // magic, version, header length
inline constexpr std::uint8_t kOwnGoalFlag = 1;    // bit 0 of a record's call flags
inline constexpr std::uint8_t kClockCallFlag = 2;  // bit 1 (version 4 on)

// magic, tick count, match hash; version 2 on adds the CRC-32 of every byte before it.
inline std::size_t TrailerBytes(std::uint32_t version) { return version == 1 ? 24 : 28; }

inline std::string FileError(const std::string& path, const std::string& what) {
  return "replay file '" + path + "': " + what;
}

// The enum fields a record may hold; "" when they are all in range, else what is wrong.
// Writer and reader apply the same check, so whatever is written reads back.
std::string RecordRangeError(const TickRecord& t);

inline constexpr double kPositionUnitsPerMetre = 10000.0;  // 0.1 mm
inline constexpr double kHeadingUnitsPerTurn = 65536.0;    // 2^-16 turns
inline constexpr double kVelocityUnitsPerMps = 1000.0;     // 1 mm/s
inline constexpr double kTurnRateUnitsPerRadps = 100.0;    // 0.01 rad/s
inline constexpr double kRateUnitsMax = 32767.0;  // both saturate here (i16, symmetric)

inline void PutU8(std::string& out, std::uint8_t v) {
  out.push_back(static_cast<char>(v));
}
inline void PutU16(std::string& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) PutU8(out, static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) PutU8(out, static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void PutU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) PutU8(out, static_cast<std::uint8_t>(v >> (8 * i)));
}
inline std::uint16_t GetU16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t GetU32(const unsigned char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
inline std::uint64_t GetU64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// round(v * 1e4), rounding halves away from zero. `what` names the value in errors.
inline std::int32_t PositionUnits(double v, const std::string& what = "position") {
  const double units = std::round(v * kPositionUnitsPerMetre);
  // Both bounds are exact in double; the negated comparison also rejects NaN.
  if (!(units >= -2147483648.0 && units <= 2147483647.0)) {
    throw std::invalid_argument(
        what + " = " + std::to_string(v) +
        " m cannot be stored; allowed: finite, within +-214748 m");
  }
  return static_cast<std::int32_t>(units);
}
inline double PositionFromUnits(std::int32_t units) {
  return static_cast<double>(units) / kPositionUnitsPerMetre;
}

// round(h / 2pi * 65536) mod 65536.
inline std::uint16_t HeadingUnits(double h, const std::string& what = "heading") {
  if (!std::isfinite(h)) {
    throw std::invalid_argument(what + " = " + std::to_string(h) +
                                " rad cannot be stored; allowed: a finite angle");
  }
  double turns = h / (2.0 * kPi);
  turns -= std::floor(turns);  // [0, 1]
  const double units = std::round(turns * kHeadingUnitsPerTurn);
  return static_cast<std::uint16_t>(static_cast<std::uint32_t>(units) & 0xFFFFu);
}
// Back to radians in [-pi, pi).
inline double HeadingFromUnits(std::uint16_t units) {
  const int s =
      units >= 32768 ? static_cast<int>(units) - 65536 : static_cast<int>(units);
  return static_cast<double>(s) * (2.0 * kPi / kHeadingUnitsPerTurn);
}

// round(v * units_per), rounding halves away from zero, clamped to +-32767. `what` names
// the value in errors, `unit` its unit.
inline std::int16_t RateUnits(double v, double units_per, const std::string& what,
                              const char* unit) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(what + " = " + std::to_string(v) + " " + unit +
                                " cannot be stored; allowed: a finite number (beyond +-" +
                                FormatDouble(kRateUnitsMax / units_per) + " " + unit +
                                " it is stored as that bound)");
  }
  const double units =
      std::clamp(std::round(v * units_per), -kRateUnitsMax, kRateUnitsMax);
  return static_cast<std::int16_t>(units);
}
inline std::int16_t VelocityUnits(double v, const std::string& what = "velocity") {
  return RateUnits(v, kVelocityUnitsPerMps, what, "m/s");
}
inline std::int16_t TurnRateUnits(double w, const std::string& what = "turn rate") {
  return RateUnits(w, kTurnRateUnitsPerRadps, what, "rad/s");
}
inline double VelocityFromUnits(std::int16_t units) {
  return static_cast<double>(units) / kVelocityUnitsPerMps;
}
inline double TurnRateFromUnits(std::int16_t units) {
  return static_cast<double>(units) / kTurnRateUnitsPerRadps;
}

}  // namespace replay_codec
}  // namespace pitchlab
