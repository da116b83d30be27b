#include "experiments/plot/heatmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/plot/svg_canvas.h"

namespace pitchlab {
namespace {

// Blue (t = 0) to white (0.5) to red (1), as "#rrggbb".
std::string Diverging(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double b[3] = {33, 102, 172}, w[3] = {247, 247, 247}, r[3] = {178, 24, 43};
  double c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = t < 0.5 ? b[k] + (w[k] - b[k]) * (t / 0.5)
                   : w[k] + (r[k] - w[k]) * ((t - 0.5) / 0.5);
  }
  return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(std::lround(c[0])),
                     static_cast<int>(std::lround(c[1])),
                     static_cast<int>(std::lround(c[2])));
}

// Cell edges: midpoints between centres, extended by half a step at the ends.
std::vector<double> Edges(const std::vector<double>& c) {
  std::vector<double> e(c.size() + 1);
  if (c.size() == 1) {
    e[0] = c[0] - 0.5;
    e[1] = c[0] + 0.5;
    return e;
  }
  for (std::size_t i = 1; i < c.size(); ++i) e[i] = 0.5 * (c[i - 1] + c[i]);
  e[0] = c[0] - (e[1] - c[0]);
  e[c.size()] = c.back() + (c.back() - e[c.size() - 1]);
  return e;
}

void CheckHeatmap(const Heatmap& map) {
  if (map.x.empty() || map.y.empty()) {
    throw std::invalid_argument("heatmap '" + map.title +
                                "': x and y grids must not be empty");
  }
  if (map.values.size() != map.x.size() * map.y.size()) {
    throw std::invalid_argument("heatmap '" + map.title + "': values has " +
                                std::to_string(map.values.size()) +
                                " entries; expected x (" + std::to_string(map.x.size()) +
                                ") * y (" + std::to_string(map.y.size()) + ")");
  }
  for (double v : map.x) {
    if (!std::isfinite(v)) throw std::invalid_argument("heatmap: x grid must be finite");
  }
  for (double v : map.y) {
    if (!std::isfinite(v)) throw std::invalid_argument("heatmap: y grid must be finite");
  }
}

// The colour scale's range: the finite values', centred on 0 (white) when they change
// sign, since the sign is what one reads first.
void ColourRange(const Heatmap& map, double* lo, double* hi) {
  bool any = false;
  svg::FiniteRange(map.values, lo, hi, &any);
  if (!any) *lo = 0, *hi = 1;
  if (*lo < 0 && *hi > 0) {
    const double m = std::max(-*lo, *hi);
    *lo = -m;
    *hi = m;
  }
  if (*lo == *hi) *lo -= 1, *hi += 1;
}

// Shows exactly the cells, with the nice ticks that fall inside them.
void Clip(svg::Axis& a, double lo, double hi) {
  a.lo = lo;
  a.hi = hi;
  std::vector<double> t;
  for (double v : a.ticks) {
    if (v >= lo - 1e-12 && v <= hi + 1e-12) t.push_back(v);
  }
  a.ticks = t;
}

std::string Cells(const Heatmap& map, const svg::Frame& f, const std::vector<double>& xe,
                  const std::vector<double>& ye, double vlo, double vhi) {
  const bool labels = map.x.size() * map.y.size() <= 144;
  std::string out = "<g class=\"cells\">\n";
  for (std::size_t iy = 0; iy < map.y.size(); ++iy) {
    for (std::size_t ix = 0; ix < map.x.size(); ++ix) {
      const double v = map.values[iy * map.x.size() + ix];
      const double x0 = f.X(xe[ix]), x1 = f.X(xe[ix + 1]);
      const double y0 = f.Y(ye[iy + 1]), y1 = f.Y(ye[iy]);
      const std::string fill =
          std::isfinite(v) ? Diverging((v - vlo) / (vhi - vlo)) : std::string("#bdbdbd");
      out += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
          svg::Num(x0), svg::Num(y0), svg::Num(x1 - x0), svg::Num(y1 - y0), fill);
      if (labels) {
        out +=
            svg::Text(0.5 * (x0 + x1), 0.5 * (y0 + y1) + 4,
                      std::isfinite(v) ? fmt::format("{:.3g}", v) : "n/a", "middle", 10);
      }
    }
  }
  return out + "</g>\n";
}

// The colour bar right of the map `f`.
std::string ColourBar(const svg::Frame& f, double vlo, double vhi,
                      const std::string& label) {
  svg::Frame bar;
  bar.left = f.left + f.width + 40;
  bar.top = f.top;
  bar.width = 22;
  bar.height = f.height;
  bar.y = svg::NiceAxis(vlo, vhi, 5);
  bar.y.lo = vlo;
  bar.y.hi = vhi;
  constexpr int kSteps = 32;
  std::string out;
  for (int k = 0; k < kSteps; ++k) {
    const double a = vlo + (vhi - vlo) * k / kSteps,
                 b = vlo + (vhi - vlo) * (k + 1) / kSteps;
    out +=
        fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
                    svg::Num(bar.left), svg::Num(bar.Y(b)), svg::Num(bar.width),
                    svg::Num(bar.Y(a) - bar.Y(b)), Diverging((k + 0.5) / kSteps));
  }
  for (double t : bar.y.ticks) {
    if (t < vlo - 1e-12 || t > vhi + 1e-12) continue;
    out +=
        svg::Text(bar.left + bar.width + 5, bar.Y(t) + 4, svg::TickLabel(t), "start", 10);
  }
  return out + svg::Text(bar.left + bar.width / 2, bar.top - 8, label, "middle", 11);
}

}  // namespace

std::string HeatmapSvg(const Heatmap& map) {
  CheckHeatmap(map);
  double vlo = 0, vhi = 1;
  ColourRange(map, &vlo, &vhi);
  const std::vector<double> xe = Edges(map.x), ye = Edges(map.y);
  svg::Frame f;
  f.width = 500;
  f.x = svg::NiceAxis(xe.front(), xe.back());
  f.y = svg::NiceAxis(ye.front(), ye.back());
  Clip(f.x, xe.front(), xe.back());
  Clip(f.y, ye.front(), ye.back());
  std::string out = svg::Open(760, 440, map.title);
  out += Cells(map, f, xe, ye, vlo, vhi);
  out += svg::Axes(f, map.x_label, map.y_label);
  out += ColourBar(f, vlo, vhi, map.value_label);
  return out + svg::Close();
}

}  // namespace pitchlab
