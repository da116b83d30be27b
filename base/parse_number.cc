#include "base/parse_number.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pitchlab {
namespace {

// std::from_chars over the whole of `text`: nullopt when it is empty, when from_chars
// stops before the end or when the value does not fit T.
template <typename T, typename... Format>
std::optional<T> WholeText(std::string_view text, Format... format) {
  T value{};
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value, format...);
  if (text.empty() || ec != std::errc() || end != last) return std::nullopt;
  return value;
}

// `text` without a leading '+' (std::from_chars takes only '-'); a '+' before a '-'
// stays, so that "+-5" is refused.
std::string_view WithoutPlus(std::string_view text) {
  if (text.size() >= 2 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

[[noreturn]] void Refuse(std::string_view text, std::string_view what,
                         std::string_view expected) {
  throw std::invalid_argument(std::string(what) + " must be " + std::string(expected) +
                              ", got '" + std::string(text) + "'");
}

}  // namespace

std::optional<std::int64_t> ParseInt64(std::string_view text) {
  return WholeText<std::int64_t>(WithoutPlus(text), 10);
}

std::optional<std::uint64_t> ParseUint64(std::string_view text) {
  return WholeText<std::uint64_t>(text, 10);
}

std::optional<std::uint64_t> ParseHex64(std::string_view text) {
  return WholeText<std::uint64_t>(text, 16);
}

std::optional<double> ParseDouble(std::string_view text, NonFinite non_finite) {
  const std::optional<double> v =
      WholeText<double>(WithoutPlus(text), std::chars_format::general);
  if (v && non_finite == NonFinite::kReject && !std::isfinite(*v)) return std::nullopt;
  return v;
}

std::int64_t ParseInt64OrThrow(std::string_view text, std::string_view what) {
  const std::optional<std::int64_t> v = ParseInt64(text);
  if (!v) Refuse(text, what, kInt64Expected);
  return *v;
}

std::uint64_t ParseUint64OrThrow(std::string_view text, std::string_view what) {
  const std::optional<std::uint64_t> v = ParseUint64(text);
  if (!v) Refuse(text, what, kUint64Expected);
  return *v;
}

std::uint64_t ParseHex64OrThrow(std::string_view text, std::string_view what) {
  const std::optional<std::uint64_t> v = ParseHex64(text);
  if (!v) Refuse(text, what, kHex64Expected);
  return *v;
}

double ParseDoubleOrThrow(std::string_view text, std::string_view what,
                          NonFinite non_finite) {
  const std::optional<double> v = ParseDouble(text, non_finite);
  if (!v) {
    Refuse(text, what,
           non_finite == NonFinite::kAccept ? kAnyDoubleExpected : kFiniteDoubleExpected);
  }
  return *v;
}

}  // namespace pitchlab
