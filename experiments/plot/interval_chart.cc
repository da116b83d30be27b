#include "experiments/plot/interval_chart.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "experiments/plot/svg_canvas.h"

namespace pitchlab {

std::string IntervalChartSvg(const IntervalChart& chart) {
  if (chart.items.empty()) {
    throw std::invalid_argument("interval chart '" + chart.title + "': no items to draw");
  }
  double lo = 0, hi = 1;
  bool any = false;
  for (const PointEstimate& p : chart.items) {
    svg::FiniteRange({p.value, p.lo, p.hi, chart.reference}, &lo, &hi, &any);
  }
  constexpr double kRow = 26;
  svg::Frame f;
  f.left = 290;
  f.width = 430;
  f.top = 40;
  f.height = kRow * static_cast<double>(chart.items.size());
  f.x = svg::NiceAxis(any ? lo : 0.0, any ? hi : 1.0);
  f.y.lo = 0;
  f.y.hi = static_cast<double>(chart.items.size());  // rows; no y ticks
  const double height = f.top + f.height + 60;
  std::string out = svg::Open(760, height, chart.title);
  out += svg::Axes(f, chart.value_label, "");
  if (std::isfinite(chart.reference)) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#666666\" "
        "stroke-dasharray=\"4 3\"/>\n",
        svg::Num(f.X(chart.reference)), svg::Num(f.top), svg::Num(f.top + f.height));
  }
  for (std::size_t i = 0; i < chart.items.size(); ++i) {
    const PointEstimate& p = chart.items[i];
    const double cy = f.top + kRow * (static_cast<double>(i) + 0.5);
    std::string label = p.label.size() > 44 ? p.label.substr(0, 41) + "..." : p.label;
    out += svg::Text(f.left - 8, cy + 4, label, "end", 11);
    out += fmt::format("<g class=\"item\" data-label=\"{}\">\n", svg::Escape(p.label));
    if (std::isfinite(p.value)) {
      // An infinite end runs to the frame's edge, with an arrow head.
      const double a = std::isfinite(p.lo) ? f.X(p.lo) : f.left;
      const double b = std::isfinite(p.hi) ? f.X(p.hi) : f.left + f.width;
      if (!std::isnan(p.lo) && !std::isnan(p.hi)) {
        out += fmt::format(
            "<line class=\"errorbar\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" "
            "stroke=\"{}\" stroke-width=\"2\"/>\n",
            svg::Num(a), svg::Num(cy), svg::Num(b), svg::Num(cy), svg::Colour(0));
        for (double end : {a, b}) {
          out += fmt::format(
              "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"{3}\" "
              "stroke-width=\"2\"/>\n",
              svg::Num(end), svg::Num(cy - 5), svg::Num(cy + 5), svg::Colour(0));
        }
      }
      out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\"/>\n",
                         svg::Num(f.X(p.value)), svg::Num(cy), svg::Colour(1));
    } else {
      out += svg::Text(f.left + 6, cy + 4, "n/a", "start", 11);
    }
    out += "</g>\n";
  }
  out += svg::Close();
  return out;
}

}  // namespace pitchlab
