// The records of a game stream (game_stream.h): one JSON object per line, sealed with a
// checksum, and the checks every game line read back must pass.
//
// A sealed record is the object's compact JSON text with "crc": "<8 hex digits>"
// appended as its last key, where the digits are the CRC-32 (base/crc32.h) of
// that text without the field, exactly as it was written:
//   {"job":0,...,"stats":{...},"crc":"1c291ca3"}   crc =
//   Crc32("{\"job\":0,...,\"stats\":{...}}")
// So a line stays readable JSON, and any change to it (a torn write, a flipped bit, an
// edited score) is told apart from a record pitchlab wrote.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace pitchlab {

// The sealed line of `record` (no '\n').
std::string SealRecord(const nlohmann::ordered_json& record);

// Opens a sealed line: "" and the object without its "crc" in *record when the
// checksum holds; else what is wrong ("not JSON", "no checksum (no 'crc' as its last
// key)", "bad checksum (the line was changed after it was written)", "not a JSON
// object"). A record that parses but fails its checksum is never returned.
std::string OpenRecord(std::string_view line, nlohmann::ordered_json* record);

// Parses an unsealed line (a version-1 stream): "" or "not JSON" / "not a JSON object".
std::string ParseUnsealed(std::string_view line, nlohmann::ordered_json* record);

// What is wrong with a game line (the fields GameJson writes), or "": each field's type
// and range; "job" equal to `expected_job` (the lines follow each other); the score
// equal to each team's goals in "stats"; the statistics consistent
// (TeamStatsJsonError); a "forfeit", when there is one, {team: "home" | "away", tick
// >= 0, reason: a non-empty string}. Fields it does not know are allowed (newer builds
// may add some). Messages name the field: "field 'job' must be an integer, got \"7\"".
std::string GameLineError(const nlohmann::ordered_json& game, std::int64_t expected_job);

}  // namespace pitchlab
