// PNG copies of SVG plots, made by Debian's rsvg-convert (package librsvg2-bin), never
// by a rasteriser of our own: every result folder gets NAME.png beside each NAME.svg
// when the tool is installed, and only the SVG (with one note on stderr) when it is not.
// A run's PNGs are rendered into memory (SvgToPngBytes) and written as every output
// file is (base/text_file.h): a write that fails (a full disk) fails the run.
// rsvg-convert writes no time stamp into the PNG, so the same SVG gives the same bytes
// with the same tool version and fonts (its text is drawn with the system's fonts).
#pragma once

#include <string>

namespace pitchlab {

// The rsvg-convert on PATH ("" when there is none).
std::string FindRsvgConvert();

// Converts `svg` into `png` (written to a hidden temporary beside it, then renamed, so
// a failure leaves no half-written PNG) with the tool `tool`. Returns "" on success,
// else what went wrong ("rsvg-convert exited with status 1 on 'ratings.svg'").
std::string SvgToPng(const std::string& tool, const std::string& svg,
                     const std::string& png);

// Renders `svg` into *png (the PNG's bytes, read from the tool's standard output: the
// tool writes no file, so a full disk or an unwritable folder is the caller's write
// error, never the tool's). Returns "" on success, else what went wrong with the tool.
std::string SvgToPngBytes(const std::string& tool, const std::string& svg,
                          std::string* png);

}  // namespace pitchlab
