// Text to numbers, in one place: every number pitchlab reads from a config, a spec, an
// option, a file name or a stream goes through these, so the same text always means the
// same number or is refused everywhere. Locale-independent (std::from_chars), and always
// the WHOLE text: "1.5x", "5 " and "" are not numbers.
//
// What is accepted, exactly:
//   - No surrounding space: " 5" and "5 " are refused (trim first where the format
//     allows space).
//   - Decimal digits only, leading zeros allowed and meaningless: "010" is ten, never
//     eight; "0x10" is not a decimal number (ParseHex64 reads hex).
//   - Signs: ParseInt64 and ParseDouble take one optional leading '+' or '-' ("+5",
//     "-5"; not "+-5", "--5" or "+"); ParseUint64 and ParseHex64 take none, so "-1" is
//     never 18446744073709551615.
//   - Doubles: digits with an optional '.' (at least one digit: "5.", ".5" and "1.25"
//     are numbers, "." is not), then an optional exponent "e"/"E", an optional sign and
//     digits ("1e-05", "2E3"); no hex floats. The value is the nearest double. A text
//     whose value does not fit a double ("1e400") or rounds to zero without being zero
//     ("1e-400") is refused, not rounded to infinity or zero.
//   - Non-finite doubles ("inf", "infinity", "nan", "nan(...)", any case, signed) only
//     when the caller asks for them (NonFinite::kAccept).
//   - Integers out of range ("9223372036854775808" for an int64) are refused.
//
// Two forms of each: Parse*() returns std::nullopt for any text it refuses, for callers
// with messages of their own (a CLI validator: `if (!ParseDouble(text)) return
// "must be " + std::string(kFiniteDoubleExpected) + ...;`); Parse*OrThrow() throws
// std::invalid_argument "WHAT must be EXPECTED, got 'TEXT'", naming what was parsed
// and what is allowed (the k*Expected texts below).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace pitchlab {

// Whether ParseDouble takes "inf", "infinity" and "nan" (see above).
enum class NonFinite { kReject, kAccept };

// What each parser accepts, in words, for messages ("must be " + kUint64Expected).
inline constexpr std::string_view kInt64Expected =
    "a whole number from -9223372036854775808 to 9223372036854775807";
inline constexpr std::string_view kUint64Expected =
    "a whole number from 0 to 18446744073709551615";
inline constexpr std::string_view kHex64Expected =
    "a hex number from 0 to ffffffffffffffff (digits 0-9, a-f, A-F; no sign, no 0x)";
inline constexpr std::string_view kFiniteDoubleExpected = "a finite decimal number";
inline constexpr std::string_view kAnyDoubleExpected = "a decimal number, inf or nan";

// A decimal integer in [-2^63, 2^63 - 1], optionally signed.
std::optional<std::int64_t> ParseInt64(std::string_view text);
// A decimal integer in [0, 2^64 - 1], unsigned: digits only.
std::optional<std::uint64_t> ParseUint64(std::string_view text);
// A hexadecimal integer in [0, 2^64 - 1]: hex digits of either case only (no "0x", no
// sign), e.g. a 16-digit match hash.
std::optional<std::uint64_t> ParseHex64(std::string_view text);
// A decimal number, optionally signed; finite unless `non_finite` is kAccept.
std::optional<double> ParseDouble(std::string_view text,
                                  NonFinite non_finite = NonFinite::kReject);

// The same, or std::invalid_argument naming `what` (e.g. "option 'seed'").
std::int64_t ParseInt64OrThrow(std::string_view text, std::string_view what);
std::uint64_t ParseUint64OrThrow(std::string_view text, std::string_view what);
std::uint64_t ParseHex64OrThrow(std::string_view text, std::string_view what);
double ParseDoubleOrThrow(std::string_view text, std::string_view what,
                          NonFinite non_finite = NonFinite::kReject);

}  // namespace pitchlab
