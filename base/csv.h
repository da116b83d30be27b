// CSV cells (RFC 4180): every CSV file pitchlab writes builds its rows from these.
#pragma once

#include <string>

namespace pitchlab {

// A text cell: as is, or in double quotes (inner quotes doubled) when it holds a comma,
// a quote or a line break.
std::string CsvField(const std::string& text);
// A number cell: the shortest round-trip decimal, or an empty cell when not finite.
std::string CsvNumber(double value);

}  // namespace pitchlab
