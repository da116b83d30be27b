#include "experiments/tournament/series_summary.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/metrics/team_metrics.h"
#include "experiments/tournament/standings.h"

namespace pitchlab {
namespace {

struct Welford {  // numerically stable running mean and variance
  int n = 0;
  double mean = 0.0, m2 = 0.0;
  void Add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / n;
    m2 += d * (x - mean);
  }
  double Sd() const { return n > 1 ? std::sqrt(m2 / (n - 1)) : 0.0; }
};

std::vector<StatSummary> SummarizeTeam(const std::vector<GameStats>& records, int team) {
  // Names in first-seen order; a mode missing from a game counts as 0 there.
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> values;
  for (std::size_t g = 0; g < records.size(); ++g) {
    for (const auto& [name, v] :
         TeamMetricValues(records[g][team], records[g][1 - team])) {
      auto [it, inserted] = values.try_emplace(name);
      if (inserted) order.push_back(name);
      it->second.resize(g, 0.0);
      it->second.push_back(v);
    }
  }
  std::vector<StatSummary> out;
  for (const std::string& name : order) {
    std::vector<double>& v = values[name];
    v.resize(records.size(), 0.0);
    Welford w;
    for (double x : v) w.Add(x);
    out.push_back({name, w.mean, w.Sd()});
  }
  return out;
}

}  // namespace

SeriesSummary Summarize(const std::vector<GameStats>& games) {
  SeriesSummary s;
  s.games = static_cast<int>(games.size());
  Welford gd;
  for (const GameStats& g : games) {
    const int d = g[0].goals - g[1].goals;
    s.a_wins += d > 0;
    s.draws += d == 0;
    s.b_wins += d < 0;
    gd.Add(d);
  }
  s.goal_diff_mean = gd.mean;
  s.goal_diff_sd = gd.Sd();
  s.a = SummarizeTeam(games, 0);
  s.b = SummarizeTeam(games, 1);
  return s;
}

nlohmann::ordered_json SummaryJson(const SeriesSummary& s) {
  nlohmann::ordered_json j;
  j["games"] = s.games;
  j["a_wins"] = s.a_wins;
  j["draws"] = s.draws;
  j["b_wins"] = s.b_wins;
  j["goal_diff_mean"] = s.goal_diff_mean;
  j["goal_diff_sd"] = s.goal_diff_sd;
  for (const auto& [key, team] : {std::pair{"a", &s.a}, std::pair{"b", &s.b}}) {
    nlohmann::ordered_json t = nlohmann::ordered_json::object();
    for (const StatSummary& st : *team) t[st.name] = {{"mean", st.mean}, {"sd", st.sd}};
    j[key] = t;
  }
  return j;
}

}  // namespace pitchlab

#include <fmt/format.h>

namespace pitchlab {

std::string SeriesTable(const SeriesSummary& s, const std::string& a_label,
                        const std::string& b_label) {
  std::string out;
  // The two labels in 20 columns, shortened in the middle (the tail tells two libraries
  // of one folder apart); whole, and the columns wider, when shortening made them alike.
  const std::vector<std::string> labels = DistinctLabels({a_label, b_label}, 20);
  const std::size_t width =
      std::max<std::size_t>(20, std::max(labels[0].size(), labels[1].size()));
  out += fmt::format("{:<32} {:>{}} {:>{}}\n", "statistic (per game)", labels[0], width,
                     labels[1], width);
  auto cell = [](const StatSummary& st) {
    return fmt::format("{:.2f} ± {:.2f}", st.mean, st.sd);
  };
  // fmt pads by characters, not bytes: "±" is one column, as the labels' are.
  for (std::size_t i = 0; i < s.a.size() && i < s.b.size(); ++i) {
    out += fmt::format("{:<32} {:>{}} {:>{}}\n", s.a[i].name, cell(s.a[i]), width,
                       cell(s.b[i]), width);
  }
  out += fmt::format(
      "{} games: {} won {}, drew {}, lost {}; goal difference {:.2f} ± {:.2f}\n", s.games,
      a_label, s.a_wins, s.draws, s.b_wins, s.goal_diff_mean, s.goal_diff_sd);
  return out;
}

}  // namespace pitchlab
