// 2-D heatmaps with a colour bar, rendered as standalone SVG: the value of a statistic
// over a grid of two parameters (a 2-D sweep).
#pragma once

#include <string>
#include <vector>

namespace pitchlab {

struct Heatmap {
  std::string title, x_label, y_label, value_label;
  std::vector<double> x, y;  // grid coordinates (column and row centres), ascending
  // values[iy * x.size() + ix]; NaN (or any non-finite value) = no data, drawn grey.
  std::vector<double> values;
};

// A complete standalone SVG document: one cell per grid point coloured on a
// blue-white-red scale over the finite values' range (centred on 0 when the range
// spans 0), a colour bar with ticks, and each cell's value printed when the grid is
// small enough to read. Throws std::invalid_argument when values.size() !=
// x.size() * y.size() or a grid is empty.
std::string HeatmapSvg(const Heatmap& map);

}  // namespace pitchlab
