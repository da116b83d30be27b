// Point estimates with error bars (e.g. tournament ratings: Elo with a 95% interval),
// one row per item, rendered as standalone SVG.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace pitchlab {

struct PointEstimate {
  std::string label;
  double value = 0.0;
  double lo = NAN, hi = NAN;  // interval ends; a non-finite end is drawn as an arrow
};

struct IntervalChart {
  std::string title, value_label;
  std::vector<PointEstimate> items;  // drawn top to bottom in this order
  double reference = NAN;            // a dashed vertical line (e.g. the anchor's 0)
};

// A complete standalone SVG document: a dot per item at `value` with a horizontal bar
// from lo to hi, labels on the left. Items whose value is not finite are listed with
// "n/a". Throws std::invalid_argument when there are no items.
std::string IntervalChartSvg(const IntervalChart& chart);

}  // namespace pitchlab
