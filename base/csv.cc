#include "base/csv.h"

#include <cmath>

#include "base/number_format.h"

namespace pitchlab {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvNumber(double value) {
  return std::isfinite(value) ? FormatDouble(value) : "";
}

}  // namespace pitchlab
