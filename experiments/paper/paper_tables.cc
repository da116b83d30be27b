#include "experiments/paper/paper_tables.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "base/interval_text.h"
#include "base/json_number.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

bool HasPaperFigure(const TeamMetric& m) {
  return m.paper_home.has_value() || m.paper_away.has_value();
}

// Whether side `t` reported the mode in any game (a declared mode is always present in
// mode_share, at 0 when never used; engine/match_stats.h).
bool Reports(const std::vector<GameStats>& games, int t, const TeamMetric& m) {
  if (m.mode.empty()) return true;
  for (const GameStats& g : games) {
    if (g[t].mode_share.contains(m.mode)) return true;
  }
  return false;
}

std::string Cell(const std::optional<stats::MeanSummary>& om) {
  if (!om) return "n/a";
  const stats::MeanSummary& m = *om;
  if (!std::isfinite(m.ci95.lo) || !std::isfinite(m.ci95.hi))
    return fmt::format("{:.2f}", m.mean);
  if (IsZeroWidth(m.ci95.lo, m.ci95.hi))
    return fmt::format("{:.2f} {}", m.mean, kNoSpreadText);
  return fmt::format("{:.2f} [{:.2f}, {:.2f}]", m.mean, m.ci95.lo, m.ci95.hi);
}

std::string PaperCell(const std::optional<double>& v) {
  return v ? fmt::format("{:.1f}", *v) : std::string("n/a");
}

nlohmann::ordered_json MeanJson(const std::optional<stats::MeanSummary>& om) {
  if (!om) return nullptr;
  return {{"mean", JsonNumber(om->mean)},
          {"ci95", {JsonNumber(om->ci95.lo), JsonNumber(om->ci95.hi)}}};
}

}  // namespace

std::vector<PaperRow> PaperRowsOfGames(const std::vector<GameStats>& games) {
  if (games.empty()) throw std::invalid_argument("paper comparison: no games to compare");
  std::vector<PaperRow> rows;
  for (const TeamMetric& m : TeamMetrics()) {
    if (!HasPaperFigure(m)) continue;
    PaperRow row{m, {}, {}};
    for (int t = 0; t < 2; ++t) {
      if (!Reports(games, t, m)) continue;
      std::vector<double> values;
      values.reserve(games.size());
      for (const GameStats& g : games) values.push_back(m.Of(g[t], g[1 - t]));
      stats::MeanSummary s;
      if (values.size() >= 2) {
        s = stats::SummarizeMean(values, m.key.c_str());
      } else {
        s.n = 1;
        s.mean = values[0];
        s.ci95 = {-INFINITY, INFINITY};
      }
      (t == 0 ? row.a : row.b) = s;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<PaperRow> PaperRowsOfEncounter(const nlohmann::ordered_json& encounter) {
  const auto& st = encounter.at("stats");
  auto ours = [&](const char* side,
                  const std::string& key) -> std::optional<stats::MeanSummary> {
    const auto& team = st.at(side);
    if (!team.contains(key)) return std::nullopt;
    const auto& j = team[key];
    stats::MeanSummary m;
    m.mean = j["mean"].is_number() ? j["mean"].get<double>() : NAN;
    m.ci95.lo = j["ci95"][0].is_number() ? j["ci95"][0].get<double>() : -INFINITY;
    m.ci95.hi = j["ci95"][1].is_number() ? j["ci95"][1].get<double>() : INFINITY;
    return m;
  };
  std::vector<PaperRow> rows;
  for (const TeamMetric& m : TeamMetrics()) {
    if (HasPaperFigure(m)) rows.push_back({m, ours("a", m.key), ours("b", m.key)});
  }
  return rows;
}

std::string PaperTableText(const std::vector<PaperRow>& rows, const std::string& a_label,
                           const std::string& b_label) {
  std::string out =
      fmt::format("{:<28} {:>24} {:>24} {:>8} {:>8}\n", "per game (mean [95% CI])",
                  a_label.substr(0, 24), b_label.substr(0, 24), "paper H", "paper A");
  for (const PaperRow& r : rows) {
    out += fmt::format("{:<28} {:>24} {:>24} {:>8} {:>8}\n", r.metric.label, Cell(r.a),
                       Cell(r.b), PaperCell(r.metric.paper_home),
                       PaperCell(r.metric.paper_away));
  }
  return out;
}

std::string PaperTableMarkdown(const std::vector<PaperRow>& rows,
                               const std::string& a_label, const std::string& b_label) {
  std::string out = fmt::format(
      "| per game | paper: its team | ours: {} [95% CI] | paper: default team | ours: {} "
      "[95% CI] |\n|---|---|---|---|---|\n",
      a_label, b_label);
  for (const PaperRow& r : rows) {
    out += fmt::format("| {} | {} | {} | {} | {} |\n", r.metric.label,
                       PaperCell(r.metric.paper_home), Cell(r.a),
                       PaperCell(r.metric.paper_away), Cell(r.b));
  }
  return out;
}

nlohmann::ordered_json PaperTableJson(const std::vector<PaperRow>& rows) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const PaperRow& r : rows) {
    j[r.metric.key] = {
        {"label", r.metric.label},
        {"paper",
         {r.metric.paper_home ? nlohmann::ordered_json(*r.metric.paper_home) : nullptr,
          r.metric.paper_away ? nlohmann::ordered_json(*r.metric.paper_away) : nullptr}},
        {"a", MeanJson(r.a)},
        {"b", MeanJson(r.b)}};
  }
  return j;
}

bool IsPaperPairing(const std::string& a_spec, const std::string& b_spec) {
  try {
    return ParseSpec(a_spec).name == "principle" &&
           ParseSpec(b_spec).name == "simurosot_default";
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace pitchlab
