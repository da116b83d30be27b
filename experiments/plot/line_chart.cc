#include "experiments/plot/line_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/plot/svg_canvas.h"

namespace pitchlab {
namespace {

constexpr double kWidth = 760, kHeight = 440;
constexpr double kMargin = 8;       // kept free at the canvas's right edge
constexpr double kLegendGap = 16;   // from the frame to a legend entry's swatch
constexpr double kLegendText = 20;  // from the swatch to its text
constexpr int kLegendSize = 11;

std::string LegendName(const Series& s) { return svg::FirstChars(s.name, 24); }

void Check(const Series& s) {
  if (s.y.size() != s.x.size()) {
    throw std::invalid_argument(
        "line chart: series '" + s.name + "' has " + std::to_string(s.x.size()) +
        " x values but " + std::to_string(s.y.size()) + " y values; they must match");
  }
  if (s.lo.size() != s.hi.size() || (!s.lo.empty() && s.lo.size() != s.x.size())) {
    throw std::invalid_argument(
        "line chart: series '" + s.name +
        "': lo and hi must both be empty or have one value per x");
  }
}

// The band of one series as polygons, one per run of points where x, lo and hi are all
// finite (an infinite interval end, e.g. with one sample, breaks the band).
std::string Band(const svg::Frame& f, const Series& s, const char* colour) {
  std::string out;
  std::size_t i = 0;
  const std::size_t n = s.lo.size();
  auto ok = [&](std::size_t k) {
    return std::isfinite(s.x[k]) && std::isfinite(s.lo[k]) && std::isfinite(s.hi[k]);
  };
  while (i < n) {
    if (!ok(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && ok(j)) ++j;
    std::string pts;
    for (std::size_t k = i; k < j; ++k) {
      pts += fmt::format("{},{} ", svg::Num(f.X(s.x[k])), svg::Num(f.Y(s.hi[k])));
    }
    for (std::size_t k = j; k-- > i;) {
      pts += fmt::format("{},{} ", svg::Num(f.X(s.x[k])), svg::Num(f.Y(s.lo[k])));
    }
    pts.pop_back();
    out += fmt::format(
        "<polygon class=\"band\" points=\"{}\" fill=\"{}\" fill-opacity=\"0.18\" "
        "stroke=\"none\"/>\n",
        pts, colour);
    i = j;
  }
  return out;
}

}  // namespace

std::string LineChartSvg(const LineChart& chart) {
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  bool xany = false, yany = false;
  for (const Series& s : chart.series) {
    Check(s);
    svg::FiniteRange(s.x, &xlo, &xhi, &xany);
    svg::FiniteRange(s.y, &ylo, &yhi, &yany);
    svg::FiniteRange(s.lo, &ylo, &yhi, &yany);
    svg::FiniteRange(s.hi, &ylo, &yhi, &yany);
  }
  for (const LineChart::XMark& m : chart.marks) {
    if (std::isfinite(m.x)) svg::FiniteRange({m.x}, &xlo, &xhi, &xany);
  }
  svg::Frame f;
  // The legend sits right of the frame and must end on the canvas: the frame gives up
  // what the longest entry needs (svg::TextWidth, a bound for the font drawn).
  double legend = 0;
  for (const Series& s : chart.series) {
    legend = std::max(legend, kLegendText + svg::TextWidth(LegendName(s), kLegendSize));
  }
  f.width = std::min(520.0, kWidth - kMargin - kLegendGap - legend - f.left);
  f.x = svg::NiceAxis(xany ? xlo : 0.0, xany ? xhi : 1.0);
  f.y = svg::NiceAxis(yany ? ylo : 0.0, yany ? yhi : 1.0);

  std::string out = svg::Open(kWidth, kHeight, chart.title);
  out += svg::Axes(f, chart.x_label, chart.y_label);
  for (std::size_t si = 0; si < chart.series.size(); ++si) {
    const Series& s = chart.series[si];
    const char* colour = svg::Colour(si);
    out += fmt::format("<g class=\"series\" data-name=\"{}\">\n", svg::Escape(s.name));
    if (!s.lo.empty()) out += Band(f, s, colour);
    // The curve: one path, a new subpath after each non-finite point.
    std::string d;
    bool pen_down = false;
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        pen_down = false;
        continue;
      }
      d += fmt::format("{}{},{} ", pen_down ? "L" : "M", svg::Num(f.X(s.x[k])),
                       svg::Num(f.Y(s.y[k])));
      pen_down = true;
    }
    if (!d.empty() && !chart.points_only) {
      d.pop_back();
      out += fmt::format(
          "<path class=\"line\" d=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"2\"/>\n",
          d, colour);
    }
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n",
                         svg::Num(f.X(s.x[k])), svg::Num(f.Y(s.y[k])),
                         chart.points_only ? "3.00" : "2.50", colour);
    }
    out += "</g>\n";
    // Legend entry, right of the frame.
    const double ly = f.top + 10 + 20 * static_cast<double>(si);
    const double lx = f.left + f.width + kLegendGap;
    out +=
        fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"4\" fill=\"{}\"/>\n",
                    svg::Num(lx), svg::Num(ly - 4), colour);
    out += svg::Text(lx + kLegendText, ly, LegendName(s), "start", kLegendSize);
  }
  for (const LineChart::XMark& m : chart.marks) {
    if (!std::isfinite(m.x)) continue;
    const double x = f.X(m.x);
    out += fmt::format(
        "<line class=\"mark\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" "
        "stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"/>\n",
        svg::Num(x), svg::Num(f.top), svg::Num(f.top + f.height));
    // The label right of its line, or left of it where it would leave the canvas.
    const std::string label = svg::FirstChars(m.label, 40);
    const bool fits = x + 4 + svg::TextWidth(label, 11) <= kWidth - kMargin;
    out += svg::Text(fits ? x + 4 : x - 4, f.top + 12, label, fits ? "start" : "end", 11);
  }
  out += svg::Close();
  return out;
}

}  // namespace pitchlab
