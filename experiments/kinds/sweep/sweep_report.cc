#include "experiments/kinds/sweep/sweep_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "base/csv.h"
#include "base/number_format.h"
#include "experiments/config/opponent_pool.h"
#include "experiments/plot/heatmap.h"
#include "experiments/plot/line_chart.h"
#include "experiments/report/markdown.h"
#include "strategies/core/display_name.h"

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
  const SweepSection& w = t.sweep;
  Heatmap m;
  m.title = fmt::format("{} vs {}", h.label, w.opponents[q]);
  m.x_label = w.params[1].name;
  m.y_label = w.params[0].name;
  m.value_label = h.file;
  m.x = GridValues(w.params[1]);
  m.y = GridValues(w.params[0]);
  for (std::size_t p = 0; p < t.points.size(); ++p)
    m.values.push_back(Value(t.rows[p][q], h.key)[0]);
  return m;
}

// The curve of headline `h` against parameter k over the points `group` (indices), one
// series per opponent, and the pooled one (`pooled`, when given).
LineChart ChartOf(const SweepTable& t, const Headline& h, std::size_t k, bool lhs,
                  const std::vector<int>& group, const std::vector<PooledValue>* pooled,
                  std::optional<double> mark) {
  const SweepSection& w = t.sweep;
  LineChart chart;
  chart.title = fmt::format("{} against {} (95% intervals)", h.label, w.params[k].name);
  chart.x_label = w.params[k].name;
  chart.y_label = h.label;
  chart.points_only = lhs;
  std::vector<int> order = group;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return t.points[a].values[k] < t.points[b].values[k];
  });
  for (std::size_t q = 0; q < w.opponents.size(); ++q) {
    Series s;
    s.name = "vs " + DisplayName(w.opponents[q]);  // name= gives a long spec a short one
    for (int p : order) {
      const auto v = Value(t.rows[p][q], h.key);
      s.x.push_back(t.points[p].values[k]);
      s.y.push_back(v[0]);
      s.lo.push_back(v[1]);
      s.hi.push_back(v[2]);
    }
    chart.series.push_back(std::move(s));
  }
  if (pooled != nullptr) {
    Series s;
    s.name = "vs the pool (weighted)";
    for (int p : order) {
      s.x.push_back(t.points[p].values[k]);
      s.y.push_back((*pooled)[p].value);
      s.lo.push_back((*pooled)[p].lo);
      s.hi.push_back((*pooled)[p].hi);
    }
    chart.series.push_back(std::move(s));
  }
  if (mark) {
    const std::string& label = w.params[k].mark_label;
    chart.marks.push_back(
        {*mark, label.empty() ? w.params[k].name + " = " + FormatDouble(*mark) : label});
  }
  return chart;
}

// The points of group g: every point for a 1-D grid, slice g's for slices.
std::vector<int> GroupPoints(const SweepTable& t, int g) {
  std::vector<int> out;
  for (std::size_t p = 0; p < t.points.size(); ++p) {
    if (t.sweep.design != "slices" || t.points[p].slice == g) {
      out.push_back(static_cast<int>(p));
    }
  }
  return out;
}

// The mark of parameter k: its own, or in a slices design the base value.
std::optional<double> MarkOf(const SweepTable& t, std::size_t k) {
  const SweepParam& p = t.sweep.params[k];
  if (p.mark) return p.mark;
  if (!t.base_values.empty()) return t.base_values[k];
  return std::nullopt;
}

// Groups along one parameter: (parameter index) per group.
std::vector<std::size_t> Groups(const SweepTable& t) {
  const SweepSection& w = t.sweep;
  std::vector<std::size_t> out;
  if (w.design == "slices") {
    for (std::size_t k = 0; k < w.params.size(); ++k) out.push_back(k);
  } else if (w.design == "grid" && w.params.size() == 1) {
    out.push_back(0);
  }
  return out;
}

std::string Fmt(double v, int decimals = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals)
                          : (v > 0 ? "inf" : "-inf");
}

std::string PooledText(const PooledValue& v) {
  return Fmt(v.value) + " [" + Fmt(v.lo) + ", " + Fmt(v.hi) + "]";
}

// "## The answer": per group the best value, the values within noise of it, the mark,
// the bound and the resolution; with several opponents, the pooled table.
std::string AnswerMarkdown(const SweepTable& t, const SweepAnswer& a) {
  const SweepSection& w = t.sweep;
  const bool pooled = w.opponents.size() > 1;
  std::string md;
  if (!a.best.empty()) {
    md += "## The answer\n\n";
    md +=
        pooled
            ? "Ranked by goal difference per game against the opponents pooled by their "
              "weights ("
            : "Ranked by goal difference per game (";
    md +=
        "the best's 95% interval; \"within noise\": points the best does not beat at "
        "95%, whose values span the interval given for the best value; resolution: "
        "the difference two points must have to be told apart).\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const BestOfGroup& b : a.best) {
      std::string mark = "n/a";
      if (b.mark) {
        mark = FormatDouble(*b.mark) + (b.mark_inside ? ": inside" : ": outside");
      }
      rows.push_back({b.param, FormatDouble(b.best_value), PooledText(b.best_result),
                      "[" + FormatDouble(b.lo) + ", " + FormatDouble(b.hi) + "] (" +
                          std::to_string(b.within_noise.size()) + " of " +
                          std::to_string(b.points.size()) + " points" +
                          (b.contiguous ? "" : ", with gaps") + ")",
                      mark, b.on_bound ? "yes" : "no", Fmt(b.resolution)});
    }
    md += MarkdownTable(
              {"parameter", "best value", "goal diff at best", "within noise of the best",
               "mark", "best on a bound", "resolution (goals/game)"},
              rows) +
          "\n";
    for (const BestOfGroup& b : a.best) {
      md += fmt::format(
          "- **{}**: best {} ({} goals per game{}); values {} to {} are within "
          "noise of it{}{}{}.\n",
          b.param, FormatDouble(b.best_value), PooledText(b.best_result),
          pooled ? " against the pool" : "", FormatDouble(b.lo), FormatDouble(b.hi),
          b.contiguous ? "" : " (not all of them: some values between are worse)",
          b.mark ? fmt::format("; {} {} inside that interval", FormatDouble(*b.mark),
                               b.mark_inside ? "lies" : "does not lie")
                 : "",
          b.on_bound ? "; the best is on the swept range's bound, so the optimum "
                       "may lie beyond it"
                     : "");
    }
    md += "\n";
  }
  if (pooled) {
    md += "## vs the pool (weighted)\n\nWeights: ";
    const std::vector<double> shares = NormalisedWeights(w.weights);
    for (std::size_t q = 0; q < w.opponents.size(); ++q) {
      md += fmt::format("{}`{}` {:.3g}", q ? ", " : "", DisplayName(w.opponents[q]),
                        shares[q]);
    }
    md += ".\n\n";
    std::vector<std::string> header;
    for (const SweepParam& p : w.params) header.push_back(p.name);
    header.push_back("goal diff");
    header.push_back("score");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t p = 0; p < t.points.size(); ++p) {
      std::vector<std::string> r;
      for (double v : t.points[p].values) r.push_back(FormatDouble(v));
      r.push_back(PooledText(a.goal_diff[p]));
      r.push_back(PooledText(a.score[p]));
      rows.push_back(r);
    }
    md += MarkdownTable(header, rows) + "\n";
  }
  return md;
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
  const SweepSection& w = t.sweep;
  std::string csv = "point";
  for (const SweepParam& p : w.params) csv += "," + p.name;
  csv += ",opponent,pairs,games,wins,draws,losses";
  for (const char* k : {"score", "elo", "goal_diff"})
    csv += fmt::format(",{0},{0}_lo,{0}_hi", k);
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

SweepAnswer AnswerSweep(const SweepTable& t) {
  const SweepSection& w = t.sweep;
  SweepAnswer a;
  for (std::size_t p = 0; p < t.points.size(); ++p) {
    a.goal_diff.push_back(PoolRows(t.rows[p], w.weights, "goal_diff"));
    a.score.push_back(PoolRows(t.rows[p], w.weights, "score"));
  }
  for (std::size_t k : Groups(t)) {
    std::vector<double> x;
    for (const SweepPoint& p : t.points) x.push_back(p.values[k]);
    a.best.push_back(BestInGroup(w.params[k].name, GroupPoints(t, static_cast<int>(k)), x,
                                 a.goal_diff, MarkOf(t, k)));
  }
  return a;
}

nlohmann::ordered_json AnswerJson(const SweepTable& t, const SweepAnswer& a) {
  const SweepSection& w = t.sweep;
  nlohmann::ordered_json j;
  const std::vector<double> shares = NormalisedWeights(w.weights);
  nlohmann::ordered_json weights = nlohmann::ordered_json::array();
  for (std::size_t q = 0; q < w.opponents.size(); ++q) {
    weights.push_back(
        {{"opponent", w.opponents[q]}, {"weight", w.weights[q]}, {"share", shares[q]}});
  }
  j["weights"] = weights;
  nlohmann::ordered_json pooled = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < t.points.size(); ++p) {
    nlohmann::ordered_json values;
    for (std::size_t k = 0; k < w.params.size(); ++k)
      values[w.params[k].name] = t.points[p].values[k];
    nlohmann::ordered_json row = {{"point", p}, {"values", values}};
    if (t.points[p].slice >= 0) row["slice"] = w.params[t.points[p].slice].name;
    row["goal_diff"] = PooledJson(a.goal_diff[p]);
    row["score"] = PooledJson(a.score[p]);
    pooled.push_back(row);
  }
  j["pooled"] = pooled;
  nlohmann::ordered_json best = nlohmann::ordered_json::array();
  for (const BestOfGroup& b : a.best) best.push_back(BestJson(b));
  j["best"] = best;
  return j;
}

std::vector<std::pair<std::string, std::string>> SweepPlots(const SweepTable& t,
                                                            const SweepAnswer& a) {
  const SweepSection& w = t.sweep;
  const bool lhs = w.design == "lhs";
  const bool slices = w.design == "slices";
  const std::size_t n_opp = w.opponents.size();
  std::vector<int> all;
  for (std::size_t p = 0; p < t.points.size(); ++p) all.push_back(static_cast<int>(p));
  std::vector<std::pair<std::string, std::string>> files;
  for (const Headline& h : kHeadlines) {
    if (!lhs && !slices && w.params.size() == 2) {
      for (std::size_t q = 0; q < n_opp; ++q) {
        files.emplace_back(
            fmt::format("{}{}.svg", h.file, n_opp > 1 ? fmt::format("_vs{}", q) : ""),
            HeatmapSvg(HeatmapOf(t, h, static_cast<int>(q))));
      }
      continue;
    }
    const std::string key = h.key;
    const std::vector<PooledValue>* pooled = n_opp < 2            ? nullptr
                                             : key == "goal_diff" ? &a.goal_diff
                                             : key == "score"     ? &a.score
                                                                  : nullptr;
    for (std::size_t k = 0; k < (lhs || slices ? w.params.size() : 1); ++k) {
      const std::vector<int> group = slices ? GroupPoints(t, static_cast<int>(k)) : all;
      files.emplace_back(lhs || slices
                             ? fmt::format("{}_{}.svg", h.file, w.params[k].name)
                             : fmt::format("{}.svg", h.file),
                         LineChartSvg(ChartOf(t, h, k, lhs, group, pooled,
                                              lhs ? std::nullopt : MarkOf(t, k))));
    }
  }
  return files;
}

std::string SweepMarkdown(const SweepTable& t, const SweepAnswer& a,
                          const std::vector<std::string>& plots) {
  const RunContext& c = t.run;
  const SweepSection& w = t.sweep;
  std::vector<std::string> names;
  for (const SweepParam& p : w.params) names.push_back(p.name);
  std::string md = fmt::format(
      "Sweep ({}) of `{}` over {}: {} points x {} opponent(s), {} pairs each of "
      "{:g}-minute games, seed {}. Means per game from the swept team's side, 95% "
      "intervals over pairs.\n\n",
      w.design, w.strategy, nlohmann::ordered_json(names).dump(), t.points.size(),
      w.opponents.size(), c.pairs, c.minutes, c.seed);
  if (!w.pool.empty()) md += "Opponents from the pool `" + w.pool + "`.\n\n";
  md += AnswerMarkdown(t, a);
  for (std::size_t q = 0; q < w.opponents.size(); ++q) {
    md += "## vs `" + w.opponents[q] + "`\n\n";
    std::vector<std::string> header = names;
    for (const char* h :
         {"goal diff", "score", "Elo", "possession %", "passes", "fouls", "shots"}) {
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
