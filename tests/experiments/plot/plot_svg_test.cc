// SVG writers: well-formed standalone documents, the data drawn, finite numbers only,
// deterministic text.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "experiments/plot/heatmap.h"
#include "experiments/plot/interval_chart.h"
#include "experiments/plot/line_chart.h"
#include "experiments/plot/svg_canvas.h"
#include "experiments/tune/tune_outputs.h"

namespace pitchlab {
namespace {

int Count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// Parse-level checks: one <svg> root closed at the end, balanced groups, no nan/inf in
// any attribute value.
void ExpectWellFormed(const std::string& svg) {
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(Count(svg, "<svg"), 1);
  EXPECT_EQ(Count(svg, "<g "), Count(svg, "</g>"));
  EXPECT_EQ(Count(svg, "<text"), Count(svg, "</text>"));
  // Every attribute value: the text between =" and the next ". (A plain scan: GCC 12
  // warns falsely inside <regex> under the sanitizer build's -Werror.)
  int values = 0;
  for (std::size_t at = svg.find("=\""); at != std::string::npos;
       at = svg.find("=\"", at)) {
    const std::size_t begin = at + 2;
    const std::size_t end = svg.find('"', begin);
    ASSERT_NE(end, std::string::npos) << "unterminated attribute at " << at;
    const std::string v = svg.substr(begin, end - begin);
    EXPECT_EQ(v.find("nan"), std::string::npos) << v;
    EXPECT_EQ(v.find("inf"), std::string::npos) << v;
    ++values;
    at = end + 1;
  }
  EXPECT_GT(values, 0);
}

TEST(LineChartSvg, DrawsSeriesBandsAndSkipsNonFinite) {
  LineChart c;
  c.title = "goal diff <vs> k1";
  c.x_label = "k1";
  c.y_label = "goals";
  c.series.push_back({"a", {0, 0.5, 1}, {1, 2, 3}, {0, 1, 2}, {2, 3, 4}});
  c.series.push_back({"b", {0, 0.5, 1}, {0, NAN, 1}, {}, {}});
  const std::string svg = LineChartSvg(c);
  ExpectWellFormed(svg);
  EXPECT_EQ(Count(svg, "class=\"line\""), 2);
  EXPECT_EQ(Count(svg, "class=\"band\""), 1);
  EXPECT_NE(svg.find("goal diff &lt;vs&gt; k1"), std::string::npos);
  // Frame: x 0..1 over 520 px from 70; y 0..4 over 330 px from 40. Point (0.5, 2) of a:
  EXPECT_NE(svg.find("L330.00,205.00"), std::string::npos) << svg;
  // b's NaN splits it into two subpaths of one point each.
  EXPECT_NE(svg.find("d=\"M70.00,370.00 M590.00,287.50\""), std::string::npos) << svg;
  EXPECT_EQ(svg, LineChartSvg(c));  // deterministic
}

// A number attribute `name` of the element starting at `at` (NaN when absent).
double Attribute(const std::string& svg, std::size_t at, const std::string& name) {
  const std::size_t end = svg.find('>', at);
  const std::size_t p = svg.find(" " + name + "=\"", at);
  if (p == std::string::npos || p > end) return NAN;
  return std::stod(svg.substr(p + name.size() + 3));
}

// Every <text> (but rotated ones) and <rect> lies inside the viewBox "0 0 W H": a text's
// box from its anchor and svg::TextWidth, its height the font size above the baseline.
void ExpectInsideViewBox(const std::string& svg) {
  const std::size_t vb = svg.find("viewBox=\"0 0 ");
  ASSERT_NE(vb, std::string::npos);
  std::istringstream dims(svg.substr(vb + 13));
  double w = 0, h = 0;
  dims >> w >> h;
  ASSERT_GT(w, 0);
  int texts = 0;
  for (std::size_t at = svg.find("<text "); at != std::string::npos;
       at = svg.find("<text ", at + 1)) {
    const std::size_t open_end = svg.find('>', at);
    if (svg.substr(at, open_end - at).find("transform=") != std::string::npos) continue;
    const std::size_t close = svg.find("</text>", open_end);
    std::string content = svg.substr(open_end + 1, close - open_end - 1);
    for (const auto& [entity, ch] : {std::pair{"&amp;", "&"},
                                     {"&lt;", "<"},
                                     {"&gt;", ">"},
                                     {"&quot;", "\""},
                                     {"&apos;", "'"}}) {
      for (std::size_t e = content.find(entity); e != std::string::npos;
           e = content.find(entity, e)) {
        content.replace(e, std::string(entity).size(), ch);
      }
    }
    const double x = Attribute(svg, at, "x"), y = Attribute(svg, at, "y");
    const double size = Attribute(svg, at, "font-size");
    const double tw = svg::TextWidth(content, size);
    const std::string head = svg.substr(at, open_end - at);
    const double left = head.find("text-anchor=\"end\"") != std::string::npos ? x - tw
                        : head.find("text-anchor=\"middle\"") != std::string::npos
                            ? x - tw / 2
                            : x;
    EXPECT_GE(left, 0) << content;
    EXPECT_LE(left + tw, w) << "'" << content << "' ends at " << left + tw
                            << ", beyond the canvas's " << w;
    EXPECT_GE(y - size, 0) << content;
    EXPECT_LE(y, h) << content;
    ++texts;
  }
  EXPECT_GT(texts, 0);
  for (std::size_t at = svg.find("<rect "); at != std::string::npos;
       at = svg.find("<rect ", at + 1)) {
    const double x = Attribute(svg, at, "x"), rw = Attribute(svg, at, "width");
    EXPECT_GE(x, 0);
    EXPECT_LE(x + rw, w) << svg.substr(at, svg.find('>', at) - at);
  }
}

TEST(LineChartSvg, TheConvergencePlotsLegendStaysOnTheCanvas) {
  // The tuning run's plot: its legend "recommended, 95% band" ran 9 px off the right.
  std::vector<ConvergencePoint> points;
  for (int g = 1; g <= 5; ++g) {
    ConvergencePoint p;
    p.generation = g;
    p.games = 100 * g;
    p.batch_best = 0.1 * g;
    p.recommended = 0.05 * g;
    p.recommended_lo = p.recommended - 0.2;
    p.recommended_hi = p.recommended + 0.2;
    points.push_back(p);
  }
  const std::string svg = ConvergenceSvg(points, "principle", "goal_diff");
  ExpectWellFormed(svg);
  ExpectInsideViewBox(svg);
  // Any legend text, however long, and a mark near the right edge stay on it too.
  LineChart c;
  c.title = "t";
  c.series.push_back({"WWWWWWWWWWWWWWWWWWWWWWWWWWWW", {0, 1}, {0, 1}, {}, {}});
  c.series.push_back({"é±≥ a label in UTF-8 ±±±±±", {0, 1}, {1, 0}, {}, {}});
  c.marks.push_back({0.999, "paper: 0.75 and a long mark label"});
  ExpectInsideViewBox(LineChartSvg(c));
}

TEST(SvgCanvas, TextWidthIsDejaVuSansAdvances) {
  // DejaVu Sans: 'W' 2025, 'i' 569, ' ' 651 units of 2048 per em.
  EXPECT_NEAR(svg::TextWidth("W", 2048), 2025, 1e-9);
  EXPECT_NEAR(svg::TextWidth("i i", 11), (569 + 651 + 569) / 2048.0 * 11, 1e-9);
  EXPECT_NEAR(svg::TextWidth("±", 10), 10, 1e-9);  // not ASCII: one em
  EXPECT_EQ(svg::TextWidth("", 11), 0);
}

TEST(LineChartSvg, RejectsMismatchedLengths) {
  LineChart c;
  c.series.push_back({"bad", {0, 1}, {1}, {}, {}});
  EXPECT_THROW(LineChartSvg(c), std::invalid_argument);
  c.series[0] = {"bad", {0, 1}, {1, 2}, {0}, {1}};
  EXPECT_THROW(LineChartSvg(c), std::invalid_argument);
}

TEST(LineChartSvg, InfiniteBandEndsBreakTheBand) {
  LineChart c;
  c.series.push_back(
      {"one pair", {0, 1, 2}, {1, 1, 1}, {-INFINITY, 0, 0}, {INFINITY, 2, 2}});
  const std::string svg = LineChartSvg(c);
  ExpectWellFormed(svg);
  EXPECT_EQ(Count(svg, "class=\"band\""), 1);
}

TEST(HeatmapSvg, OneCellPerPointAndAColourBar) {
  Heatmap m;
  m.title = "goal diff";
  m.x = {0, 1, 2};
  m.y = {10, 20};
  m.values = {-1, 0, 1, 2, NAN, -2};
  const std::string svg = HeatmapSvg(m);
  ExpectWellFormed(svg);
  const std::size_t cells = svg.find("<g class=\"cells\">");
  ASSERT_NE(cells, std::string::npos);
  EXPECT_EQ(Count(svg.substr(cells, svg.find("</g>", cells) - cells), "<rect"), 6);
  EXPECT_NE(svg.find("fill=\"#bdbdbd\""), std::string::npos);  // the NaN cell
  EXPECT_NE(svg.find("fill=\"#f7f7f7\""),
            std::string::npos);  // 0 is white (range spans 0)
  m.values.pop_back();
  EXPECT_THROW(HeatmapSvg(m), std::invalid_argument);
}

TEST(IntervalChartSvg, ErrorBarsPerItem) {
  IntervalChart c;
  c.title = "ratings";
  c.value_label = "Elo";
  c.reference = 0;
  c.items = {
      {"principle", 100, 50, 150}, {"idle", -400, -INFINITY, -300}, {"x", NAN, NAN, NAN}};
  const std::string svg = IntervalChartSvg(c);
  ExpectWellFormed(svg);
  EXPECT_EQ(Count(svg, "class=\"errorbar\""), 2);
  EXPECT_NE(svg.find(">n/a<"), std::string::npos);
  EXPECT_THROW(IntervalChartSvg(IntervalChart{}), std::invalid_argument);
}

TEST(SvgCanvas, NiceAxisAndNumbers) {
  const svg::Axis a = svg::NiceAxis(0.03, 0.97);
  EXPECT_DOUBLE_EQ(a.lo, 0.0);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  EXPECT_EQ(a.ticks.size(), 6u);  // step 0.2
  EXPECT_EQ(svg::Num(-0.001), "0.00");
  EXPECT_EQ(svg::TickLabel(0.25), "0.25");
  EXPECT_THROW(svg::Num(NAN), std::logic_error);
}

TEST(SvgCanvas, EscapeMakesAnyTextValidXml) {
  EXPECT_EQ(svg::Escape("a<b & \"c\" 'd'>"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  // Control characters XML 1.0 forbids become spaces; tab, newline and return stay.
  EXPECT_EQ(svg::Escape(std::string("x\x01y\x1fz\tw\n")), "x y z\tw\n");
}

}  // namespace
}  // namespace pitchlab
