#include "experiments/plot/svg_canvas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pitchlab::svg {

std::string Num(double v) {
  if (!std::isfinite(v)) throw std::logic_error("svg::Num: non-finite coordinate");
  std::string s = fmt::format("{:.2f}", v);
  if (s == "-0.00") s = "0.00";  // one spelling for zero
  return s;
}

std::string TickLabel(double v) {
  if (!std::isfinite(v)) return "";
  if (std::abs(v) < 1e-12) return "0";
  return fmt::format("{:.4g}", v);
}

std::string Escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default: {
        const auto u = static_cast<unsigned char>(c);
        out += (u < 0x20 && c != '\t' && c != '\n' && c != '\r') ? ' ' : c;
      }
    }
  }
  return out;
}

Axis NiceAxis(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("svg::NiceAxis: range must be finite");
  }
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  Axis a;
  const double first = std::floor(lo / step + 1e-9);
  const double last = std::ceil(hi / step - 1e-9);
  for (double k = first; k <= last + 0.5; k += 1.0) a.ticks.push_back(k * step);
  a.lo = a.ticks.front();
  a.hi = a.ticks.back();
  return a;
}

double Frame::X(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
double Frame::Y(double v) const {
  return top + height - (v - y.lo) / (y.hi - y.lo) * height;
}

double TextWidth(std::string_view text, double size) {
  // DejaVu Sans's advance widths (fonts-dejavu-core) of ' ' (32) to '~' (126), in units
  // of 1/2048 em.
  static constexpr int kAdvance[95] = {
      651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,
      651,  690,  1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,
      1716, 1716, 1716, 1087, 2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,
      604,  1343, 1141, 1767, 1532, 1612, 1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025,
      1403, 1251, 1403, 799,  690,  799,  1716, 1024, 1024, 1255, 1300, 1126, 1300, 1260,
      721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253, 1300, 1300, 842,  1067,
      803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716,
  };
  constexpr double kEm = 2048.0;
  double units = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 32 && c < 127) {
      units += kAdvance[c - 32];
    } else if ((c & 0xC0) != 0x80) {  // the first byte of any other character
      units += kEm;
    }
  }
  return units / kEm * size;
}

std::string FirstChars(std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0, end = 0;
  for (; end < text.size(); ++end) {
    if ((static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) continue;
    if (chars++ == max_chars) break;
  }
  return std::string(text.substr(0, end));
}

std::string Open(double width, double height, std::string_view title) {
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\">\n",
      Num(width), Num(height));
  s += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n",
                   Num(width), Num(height));
  s += Text(width / 2, 22, title, "middle", 15, "font-weight=\"bold\"");
  return s;
}

std::string Close() { return "</svg>\n"; }

std::string Text(double x, double y, std::string_view text, std::string_view anchor,
                 int size, std::string_view extra) {
  return fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\"{}{}>{}</text>\n",
      Num(x), Num(y), size, anchor, extra.empty() ? "" : " ", extra, Escape(text));
}

std::string Axes(const Frame& f, std::string_view x_label, std::string_view y_label) {
  std::string s = "<g class=\"axes\" stroke-width=\"1\">\n";
  for (double t : f.x.ticks) {
    const double px = f.X(t);
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e0e0e0\"/>\n",
        Num(px), Num(f.top), Num(f.top + f.height));
    s += Text(px, f.top + f.height + 16, TickLabel(t), "middle", 11);
  }
  for (double t : f.y.ticks) {
    const double py = f.Y(t);
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#e0e0e0\"/>\n",
        Num(f.left), Num(py), Num(f.left + f.width));
    s += Text(f.left - 6, py + 4, TickLabel(t), "end", 11);
  }
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#333333\"/>\n",
      Num(f.left), Num(f.top), Num(f.width), Num(f.height));
  s += Text(f.left + f.width / 2, f.top + f.height + 38, x_label, "middle", 13);
  const double yl = f.top + f.height / 2;
  s += Text(18, yl, y_label, "middle", 13,
            fmt::format("transform=\"rotate(-90 {} {})\"", Num(18), Num(yl)));
  s += "</g>\n";
  return s;
}

const char* Colour(std::size_t i) {
  // Okabe-Ito palette (colour-blind safe), black last.
  static const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                         "#E69F00", "#56B4E9", "#F0E442", "#000000"};
  return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

void FiniteRange(const std::vector<double>& v, double* lo, double* hi, bool* any) {
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    if (!*any) {
      *lo = *hi = x;
      *any = true;
    } else {
      *lo = std::min(*lo, x);
      *hi = std::max(*hi, x);
    }
  }
}

}  // namespace pitchlab::svg
