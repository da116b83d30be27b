#include "experiments/kinds/tune/tune_changes.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "experiments/report/markdown.h"

namespace pitchlab {

double TuneRangePosition(const nlohmann::ordered_json& dim, double v) {
  double lo = dim.at("lo").get<double>(), hi = dim.at("hi").get<double>();
  if (dim.value("scale", std::string("linear")) == "log" && lo > 0.0 && v > 0.0) {
    lo = std::log(lo);
    hi = std::log(hi);
    v = std::log(v);
  }
  return hi > lo ? (v - lo) / (hi - lo) : 0.0;
}

std::string TuneChangeMarkdown(const std::vector<std::pair<std::string, double>>& best,
                               const nlohmann::ordered_json& summary) {
  std::map<std::string, nlohmann::ordered_json> space;
  if (summary.contains("run") && summary["run"].contains("tune")) {
    for (const auto& p : summary["run"]["tune"]) space[p["name"].get<std::string>()] = p;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, v] : best) {
    const auto it = space.find(name);
    if (it == space.end()) {
      rows.push_back({name, "", Rounded(v), "", "", "", ""});
      continue;
    }
    const double lo = it->second["lo"].get<double>(), hi = it->second["hi"].get<double>();
    const double start = it->second["start"].get<double>();
    const double at = TuneRangePosition(it->second, v);
    const bool low = at <= 0.02, high = at >= 0.98;
    const bool log = it->second.value("scale", std::string("linear")) == "log";
    rows.push_back({name, Rounded(start), Rounded(v),
                    (v >= start ? "+" : "") + Rounded(v - start),
                    "[" + Rounded(lo) + ", " + Rounded(hi) + "]" + (log ? " log" : ""),
                    fmt::format("{:.0f}%", 100.0 * at),
                    low ? "yes (low)" : (high ? "yes (high)" : "no")});
  }
  return "What changed (the range searched, log = on a log scale; at = where the best "
         "lies "
         "in it, in the search's coordinates):\n\n" +
         MarkdownTable(
             {"parameter", "start", "best", "change", "range", "at", "on a bound"}, rows);
}

}  // namespace pitchlab
