#include "experiments/tune/tune_outputs.h"

#include <cmath>

#include "base/csv.h"
#include "experiments/plot/line_chart.h"

namespace pitchlab {
std::string TraceJsonl(const std::vector<TraceEntry>& trace,
                       const std::vector<std::string>& names, bool hall_of_fame) {
  std::string out;
  for (const TraceEntry& t : trace) {
    nlohmann::ordered_json j;
    j["eval"] = t.eval;
    j["kind"] = t.kind;
    j["generation"] = t.generation;
    j["candidate"] = t.candidate;
    j["subject"] = t.subject;
    j["against"] = t.against;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size() && i < t.params.size(); ++i) {
      params[names[i]] = t.params[i];
    }
    j["params"] = params;
    j["games"] = t.estimate.games;
    j["pairs"] = t.estimate.pairs;
    j["value"] = JsonNumber(t.estimate.value);
    j["ci95"] = {JsonNumber(t.estimate.lo), JsonNumber(t.estimate.hi)};
    if (hall_of_fame) {
      j["pool_value"] = JsonNumber(t.pool_value);
      j["opponent_index"] = t.opponent_index >= 0
                                ? nlohmann::ordered_json(t.opponent_index)
                                : nlohmann::ordered_json();
    }
    out += j.dump() + "\n";
  }
  return out;
}

std::string TraceCsv(const std::vector<TraceEntry>& trace,
                     const std::vector<std::string>& names, bool hall_of_fame) {
  std::string out = "eval,kind,generation,candidate,subject,against";
  for (const std::string& n : names) out += "," + n;
  out += ",games,pairs,value,ci95_lo,ci95_hi";
  out += hall_of_fame ? ",pool_value,opponent_index\n" : "\n";
  for (const TraceEntry& t : trace) {
    out += std::to_string(t.eval) + "," + t.kind + "," + std::to_string(t.generation) +
           "," + std::to_string(t.candidate) + "," + t.subject + "," +
           CsvField(t.against);
    for (std::size_t i = 0; i < names.size(); ++i) {
      out += "," + (i < t.params.size() ? CsvNumber(t.params[i]) : std::string());
    }
    out += "," + std::to_string(t.estimate.games) + "," +
           std::to_string(t.estimate.pairs) + "," + CsvNumber(t.estimate.value) + "," +
           CsvNumber(t.estimate.lo) + "," + CsvNumber(t.estimate.hi);
    if (hall_of_fame) {
      out += "," + CsvNumber(t.pool_value) + "," +
             (t.opponent_index >= 0 ? std::to_string(t.opponent_index) : std::string());
    }
    out += "\n";
  }
  return out;
}

std::string ConvergenceSvg(const std::vector<ConvergencePoint>& points,
                           const std::string& strategy, const std::string& objective) {
  LineChart chart;
  chart.title = "Tuning " + strategy + ": " + objective + " by games played";
  chart.x_label = "games played by the search";
  chart.y_label = objective + " (higher is better)";
  // Legend texts fit the legend's 24 characters (tune.h says what each curve is:
  // "recommended" is the pooled re-evaluated mean, the batch's best is one sample).
  Series rec{"recommended, 95% band", {}, {}, {}, {}};
  Series batch{"best of the batch", {}, {}, {}, {}};
  for (const ConvergencePoint& p : points) {
    const double x = static_cast<double>(p.games);
    rec.x.push_back(x);
    rec.y.push_back(p.recommended);
    // A band edge that is not finite (one pair) is drawn at the value itself.
    rec.lo.push_back(std::isfinite(p.recommended_lo) ? p.recommended_lo : p.recommended);
    rec.hi.push_back(std::isfinite(p.recommended_hi) ? p.recommended_hi : p.recommended);
    batch.x.push_back(x);
    batch.y.push_back(p.batch_best);
  }
  chart.series = {rec, batch};
  return LineChartSvg(chart);
}

}  // namespace pitchlab
