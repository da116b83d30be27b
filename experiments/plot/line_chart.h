// Line charts with optional interval bands, rendered as standalone SVG.
//
// A chart is a list of series sharing one x and one y axis. Each series is
// drawn as a polyline through (x[i], y[i]); when lo/hi are given (same length
// as x) a translucent band from lo[i] to hi[i] is drawn underneath, e.g. a 95%
// confidence interval. Output is deterministic text: numbers are written with
// fixed formatting and non-finite values are skipped, never printed.
#ifndef PITCHLAB_EXPERIMENTS_PLOT_LINE_CHART_H_
#define PITCHLAB_EXPERIMENTS_PLOT_LINE_CHART_H_

#include <string>
#include <vector>

namespace pitchlab {

// One curve. x and y must have the same length; lo and hi are either both
// empty (no band) or both of the same length as x.
struct Series {
  std::string name;
  std::vector<double> x, y, lo, hi;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  // Markers only, no connecting line (for scattered samples such as a Latin
  // hypercube's projection onto one parameter).
  bool points_only = false;
  // Vertical dashed lines at these x values (e.g. the paper's k1 = 0.75), each labelled
  // at the top of the frame; the x axis is widened to show them.
  struct XMark {
    double x = 0.0;
    std::string label;
  };
  std::vector<XMark> marks;
};

// Renders `chart` as a complete standalone SVG document (starts with "<svg").
// Throws std::invalid_argument naming the series when lengths disagree.
std::string LineChartSvg(const LineChart& chart);

}  // namespace pitchlab

#endif  // PITCHLAB_EXPERIMENTS_PLOT_LINE_CHART_H_
