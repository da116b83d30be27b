#include "base/number_format.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace pitchlab {

std::string FormatDouble(double value) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

void AppendFixed(std::string& out, double value, int decimals) {
  char buf[400];  // enough for any double in fixed notation with up to 60 decimals
  const auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (ec != std::errc()) throw std::runtime_error("AppendFixed: cannot format a number");
  const char* begin = buf;
  if (*begin == '-') {
    bool zero = true;
    for (const char* p = begin + 1; p != end && zero; ++p) zero = *p == '0' || *p == '.';
    if (zero) ++begin;
  }
  out.append(begin, static_cast<std::size_t>(end - begin));
}

std::string FormatFixed(double value, int decimals) {
  std::string out;
  AppendFixed(out, value, decimals);
  return out;
}

}  // namespace pitchlab
