#include "experiments/kinds/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/base/csv.h"
#include "engine/base/number_format.h"
#include "experiments/plot/heatmap.h"
#include "experiments/plot/line_chart.h"
#include "strategies/display_name.h"
#include "experiments/report/markdown.h"

namespace pitchlab {
namespace {

// The statistics plotted (and tabulated in summary.md), from the swept team's side.
struct Headline {
  const char* key;    // "goal_diff" etc. of EncounterJson, or "stats.<name>"
  const char* label;  // axis label
  const char* file;   // plot file stem
};
const Headline kHeadlines[] = {
    {"goal_diff", "goal difference per game", "goal_diff"},
    {"score", "score (points per game)", "score"},
    {"stats.possession_pct", "possession (%)", "possession"},
    {"stats.passes", "passes per game", "passes"},
    {"stats.fouls_total", "fouls per game", "fouls"},
    {"stats.shots", "shots per game", "shots"},
    {"stats.goals", "goals per game", "goals"},
};

double Num(const nlohmann::ordered_json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>().front() == '-' ? -INFINITY : INFINITY;
  return NAN;
}

// (value, lo, hi) of a headline statistic in an EncounterStats::Json row.
std::array<double, 3> Value(const nlohmann::ordered_json& enc, const std::string& key) {
  if (key.rfind("stats.", 0) == 0) {
    const auto& a = enc["stats"]["a"];
    const std::string name = key.substr(6);
    if (!a.contains(name)) return {NAN, NAN, NAN};
    const auto& ci = a[name]["ci95"];
    return {Num(a[name]["mean"]), ci[0].is_null() ? -INFINITY : Num(ci[0]),
            ci[1].is_null() ? INFINITY : Num(ci[1])};
  }
  if (!enc.contains(key)) return {NAN, NAN, NAN};
  const auto& ci = enc[key + "_ci95"];
  return {Num(enc[key]), Num(ci[0]), Num(ci[1])};
}


Heatmap HeatmapOf(const SweepTable& t, const Headline& h, int q) {
  const SweepSection& w = t.config.sweep;
  Heatmap m;
  m.title = fmt::format("{} vs {}", h.label, w.opponents[q]);
  m.x_label = w.params[1].name;
  m.y_label = w.params[0].name;
  m.value_label = h.file;
  m.x = GridValues(w.params[1]);
  m.y = GridValues(w.params[0]);
  for (std::size_t p = 0; p < t.points.size(); ++p) m.values.push_back(Value(t.rows[p][q], h.key)[0]);
  return m;
}

// The curve of headline `h` against parameter k, one series per opponent.
LineChart ChartOf(const SweepTable& t, const Headline& h, std::size_t k, bool lhs) {
  const SweepSection& w = t.config.sweep;
  LineChart chart;
  chart.title = fmt::format("{} against {} (95% intervals)", h.label, w.params[k].name);
  chart.x_label = w.params[k].name;
  chart.y_label = h.label;
  chart.points_only = lhs;
  const int n_points = static_cast<int>(t.points.size());
  for (std::size_t q = 0; q < w.opponents.size(); ++q) {
    Series s;
    s.name = "vs " + DisplayName(w.opponents[q]);  // name= gives a long spec a short one
    std::vector<int> order(n_points);
    for (int p = 0; p < n_points; ++p) order[p] = p;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return t.points[a].values[k] < t.points[b].values[k];
    });
    for (int p : order) {
      const auto v = Value(t.rows[p][q], h.key);
      s.x.push_back(t.points[p].values[k]);
      s.y.push_back(v[0]);
      s.lo.push_back(v[1]);
      s.hi.push_back(v[2]);
    }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

std::string CsvTriple(const std::array<double, 3>& v) {
  return "," + CsvNumber(v[0]) + "," + CsvNumber(v[1]) + "," + CsvNumber(v[2]);
}

}  // namespace

std::string PointsJsonl(const SweepTable& t) {
  std::string jsonl;
  for (const auto& per_point : t.rows) {
    for (const auto& j : per_point) jsonl += j.dump() + "\n";
  }
  return jsonl;
}

std::string PointsCsv(const SweepTable& t) {
  const SweepSection& w = t.config.sweep;
  std::string csv = "point";
  for (const SweepParam& p : w.params) csv += "," + p.name;
  csv += ",opponent,pairs,games,wins,draws,losses";
  for (const char* k : {"score", "elo", "goal_diff"}) csv += fmt::format(",{0},{0}_lo,{0}_hi", k);
  std::vector<std::string> stat_names;
  for (const auto& [k, v] : t.rows[0][0]["stats"]["a"].items()) stat_names.push_back(k);
  for (const std::string& k : stat_names) csv += fmt::format(",{0},{0}_lo,{0}_hi", k);
  csv += ",spec\n";
  for (std::size_t p = 0; p < t.points.size(); ++p) {
    for (std::size_t q = 0; q < w.opponents.size(); ++q) {
      const auto& j = t.rows[p][q];
      csv += std::to_string(p);
      for (double v : t.points[p].values) csv += "," + CsvNumber(v);
      csv += "," + CsvField(w.opponents[q]);
      for (const char* k : {"pairs", "games", "wins", "draws", "losses"}) {
        csv += "," + std::to_string(j.value(k, std::int64_t{0}));
      }
      for (const char* k : {"score", "elo", "goal_diff"}) csv += CsvTriple(Value(j, k));
      for (const std::string& k : stat_names) csv += CsvTriple(Value(j, "stats." + k));
      csv += "," + CsvField(t.points[p].entrant->spec) + "\n";
    }
  }
  return csv;
}

std::vector<std::pair<std::string, std::string>> SweepPlots(const SweepTable& t) {
  const SweepSection& w = t.config.sweep;
  const bool lhs = w.design == "lhs";
  const std::size_t n_opp = w.opponents.size();
  std::vector<std::pair<std::string, std::string>> files;
  for (const Headline& h : kHeadlines) {
    if (!lhs && w.params.size() == 2) {
      for (std::size_t q = 0; q < n_opp; ++q) {
        files.emplace_back(fmt::format("{}{}.svg", h.file, n_opp > 1 ? fmt::format("_vs{}", q) : ""),
                           HeatmapSvg(HeatmapOf(t, h, static_cast<int>(q))));
      }
      continue;
    }
    for (std::size_t k = 0; k < (lhs ? w.params.size() : 1); ++k) {
      files.emplace_back(lhs ? fmt::format("{}_{}.svg", h.file, w.params[k].name)
                             : fmt::format("{}.svg", h.file),
                         LineChartSvg(ChartOf(t, h, k, lhs)));
    }
  }
  return files;
}

std::string SweepMarkdown(const SweepTable& t, const std::vector<std::string>& plots) {
  const ExperimentConfig& c = t.config;
  const SweepSection& w = c.sweep;
  std::vector<std::string> names;
  for (const SweepParam& p : w.params) names.push_back(p.name);
  std::string md = fmt::format(
      "Sweep ({}) of `{}` over {}: {} points x {} opponent(s), {} pairs each of "
      "{:g}-minute games, seed {}. Means per game from the swept team's side, 95% "
      "intervals over pairs.\n\n",
      w.design, w.strategy, nlohmann::ordered_json(names).dump(), t.points.size(),
      w.opponents.size(), c.pairs, c.minutes, c.seed);
  for (std::size_t q = 0; q < w.opponents.size(); ++q) {
    md += "## vs `" + w.opponents[q] + "`\n\n";
    std::vector<std::string> header = names;
    for (const char* h : {"goal diff", "score", "Elo", "possession %", "passes", "fouls", "shots"}) {
      header.push_back(h);
    }
    std::vector<std::vector<std::string>> table;
    for (std::size_t p = 0; p < t.points.size(); ++p) {
      const auto& j = t.rows[p][q];
      std::vector<std::string> r;
      for (double v : t.points[p].values) r.push_back(FormatDouble(v));
      r.push_back(WithIntervalOf(j, "goal_diff"));
      r.push_back(WithIntervalOf(j, "score"));
      r.push_back(WithIntervalOf(j, "elo"));
      for (const char* k : {"possession_pct", "passes", "fouls_total", "shots"}) {
        const auto& a = j["stats"]["a"];
        r.push_back(a.contains(k) ? WithInterval(a[k]) : "n/a");
      }
      table.push_back(r);
    }
    md += MarkdownTable(header, table) + "\n";
  }
  md += "## Plots\n\n";
  for (const std::string& f : plots) md += "![" + f + "](" + f + ")\n";
  md += "\nEvery statistic of every point: points.csv / points.jsonl.\n";
  return md;
}

}  // namespace pitchlab
