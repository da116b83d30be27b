// Shared pieces of the SVG writers: fixed-format numbers, escaping, "nice" axis ticks,
// a plot frame that maps data to pixels, axes with grid lines, and a colour palette.
//
// Every number written to an SVG goes through Num() or TickLabel(), so a plot is a pure
// function of its data: the same chart gives the same bytes on every run and machine.
// Pixel coordinates are in SVG user units (1 unit = 1 px at 100% zoom).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pitchlab::svg {

// A coordinate or length with two decimals ("12.50"); non-finite values are a
// programming error here (callers skip them) and throw std::logic_error.
std::string Num(double v);
// An axis tick label: up to 4 significant digits, no trailing zeros ("0.25", "1200",
// "-3", "1e+06").
std::string TickLabel(double v);
// Text with &, <, >, " and ' escaped for XML; the control characters XML 1.0 does not
// allow (all below 0x20 but tab, newline and carriage return) become spaces.
std::string Escape(std::string_view text);

// A data range with tick positions at 1, 2 or 5 x 10^k steps covering it.
struct Axis {
  double lo = 0.0, hi = 1.0;  // the range drawn (the ticks' hull)
  std::vector<double> ticks;
};
// An axis covering [lo, hi] (finite; swapped if reversed) with about `target` ticks. An
// empty range (lo == hi) is widened by 1 (or by 10% of |lo|) on each side.
Axis NiceAxis(double lo, double hi, int target = 6);

// The plotting area in pixels and the data ranges it shows.
struct Frame {
  double left = 70, top = 40, width = 520, height = 330;
  Axis x, y;
  double X(double v) const;  // data x -> pixel x
  double Y(double v) const;  // data y -> pixel y (up is larger)
};

// "<svg ...>" with a white background and the title centred at the top.
std::string Open(double width, double height, std::string_view title);
std::string Close();
// Grid lines, tick marks and labels for both axes, the frame and the axis labels.
std::string Axes(const Frame& f, std::string_view x_label, std::string_view y_label);
// A text element.
std::string Text(double x, double y, std::string_view text,
                 std::string_view anchor = "start", int size = 12,
                 std::string_view extra = "");
// The width in pixels of `text` drawn at font size `size` in DejaVu Sans (Debian's
// sans-serif, which rsvg-convert and the browsers use here): the sum of its glyphs'
// advance widths, read from Debian 12's DejaVuSans.ttf for ASCII; any other character
// counts as the widest ASCII glyph (one em). Narrower fonts (Liberation Sans, Arial) fit
// within it, so a layout that reserves this much keeps the text on the canvas.
double TextWidth(std::string_view text, double size);
// The first `max_chars` characters of `text` (UTF-8: never half a character).
std::string FirstChars(std::string_view text, std::size_t max_chars);
// The i-th colour of a fixed, colour-blind friendly palette (cycles).
const char* Colour(std::size_t i);

// Min and max of the finite values in `v` into lo/hi (left untouched when none).
void FiniteRange(const std::vector<double>& v, double* lo, double* hi, bool* any);

}  // namespace pitchlab::svg
