// Numbers as text, in one place: every number pitchlab writes into a spec, a file name,
// a CSV cell, a replay or a page goes through these, so the same value always reads the
// same and reads back exactly. Locale-independent (std::to_chars).
#pragma once

#include <string>

namespace pitchlab {

// The shortest decimal that reads back as exactly `value` ("0.8", "1e-05", "0.15").
std::string FormatDouble(double value);

// `value` with `decimals` digits after the point ("%.{d}f"), never "-0.000": a sign on a
// value that prints as zero is noise. Appends to `out` (hot loops reuse one buffer).
void AppendFixed(std::string& out, double value, int decimals);
std::string FormatFixed(double value, int decimals);

}  // namespace pitchlab
