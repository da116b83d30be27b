#include "experiments/metrics/team_metrics.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "engine/referee/call.h"
#include "engine/team_stat_fields.h"

namespace pitchlab {
namespace {

using Self = const TeamMetric&;
using Stats = const TeamStats&;

double Wins(Self, Stats own, Stats other) {
  return own.goals > other.goals ? 100.0 : 0.0;
}
double StatCount(Self m, Stats s, Stats) { return m.stat->CountOf(s); }
double FoulsOfKind(Self m, Stats s, Stats) { return s.fouls[m.foul_kind]; }
double FoulsAndStalemates(Self, Stats s, Stats) { return s.TotalFouls() + s.stalemates; }
double SharePct(Self m, Stats s, Stats) { return 100.0 * (s.*m.stat->share); }
double ModeShare(Self m, Stats s, Stats) {
  const auto it = s.mode_share.find(m.mode);
  return it == s.mode_share.end() ? 0.0 : 100.0 * it->second;
}

TeamMetric Metric(std::string key, std::string label, std::string unit,
                  std::string definition, double (*value)(Self, Stats, Stats)) {
  TeamMetric m;
  m.key = std::move(key);
  m.label = std::move(label);
  m.unit = std::move(unit);
  m.definition = std::move(definition);
  m.value = value;
  return m;
}

// A tactic share; the paper's two tactics are named as the paper names them.
TeamMetric ModeMetric(const std::string& mode, bool paper_tactic = false) {
  TeamMetric m = Metric(
      ModeMetricKey(mode),
      paper_tactic ? "time in " + mode + " tactic (%)"
                   : "time in mode '" + mode + "' (%)",
      "% of the game",
      "share of the ticks in which the team reported the mode '" + mode + "'", ModeShare);
  m.mode = mode;
  return m;
}

// The per-game metric of a count statistic: its row's key, label, unit and definition.
TeamMetric CountMetric(const TeamStatField& f) {
  TeamMetric m = Metric(std::string(f.key), std::string(f.label), std::string(f.unit),
                        std::string(f.definition), StatCount);
  m.stat = &f;
  return m;
}

// The metrics derived from statistic `f` that follow it in report order.
void AddDerivedMetrics(const TeamStatField& f, std::vector<TeamMetric>& v) {
  if (f.key == "fouls_total") {
    for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
      const std::string kind = FoulKindName(static_cast<FoulKind>(k));
      TeamMetric m = Metric("fouls." + kind, "fouls: " + kind, "per game",
                            "'" + kind + "' fouls called against the team", FoulsOfKind);
      m.foul_kind = k;
      v.push_back(m);
    }
  } else if (f.key == "stalemates") {
    v.push_back(Metric("fouls_and_stalemates", "fouls and stalemates", "per game",
                       "fouls_total + stalemates: the paper's 'fouls and stalemates'",
                       FoulsAndStalemates));
  } else if (f.key == "possession") {
    TeamMetric m = Metric("possession_pct", std::string(f.label) + " (%)",
                          "% of counted ticks", std::string(f.definition), SharePct);
    m.stat = &f;
    v.push_back(m);
  }
}

// The paper's figures for metric `key` (Tables 2-4): the per-game averages of its team
// and of the default team, and its per-game values (games 1..10) averaging to them.
void Paper(std::vector<TeamMetric>& v, std::string_view key, double home,
           std::optional<double> away, std::vector<double> home_games,
           std::vector<double> away_games) {
  for (TeamMetric& m : v) {
    if (m.key != key) continue;
    m.paper_home = home;
    m.paper_away = away;
    m.paper_home_games = std::move(home_games);
    m.paper_away_games = std::move(away_games);
    return;
  }
  throw std::logic_error("the paper's figures name no metric '" + std::string(key) + "'");
}

void AttachPaperFigures(std::vector<TeamMetric>& v) {
  // "won all 10" (Table 2): a win is 100, a loss 0.
  Paper(v, "wins_pct", 100.0, 0.0, std::vector<double>(10, 100.0),
        std::vector<double>(10, 0.0));
  Paper(v, "goals", 3.0, 1.0, {3, 3, 2, 2, 3, 4, 4, 3, 4, 2},
        {2, 1, 0, 1, 1, 2, 2, 1, 0, 0});
  Paper(v, "own_goals", 0.6, 0.5, {1, 1, 0, 1, 0, 2, 1, 0, 0, 0},
        {1, 0, 2, 0, 0, 2, 0, 0, 0, 0});
  Paper(v, "disallowed_goals", 0.9, 0.8, {1, 1, 1, 1, 2, 1, 1, 0, 1, 0},
        {2, 0, 2, 0, 0, 0, 1, 2, 1, 0});
  Paper(v, "fouls_and_stalemates", 1.8, 8.7, {2, 1, 2, 1, 4, 2, 2, 0, 3, 1},
        {11, 7, 8, 5, 12, 8, 7, 13, 8, 8});
  Paper(v, "possession_pct", 72.3, 27.7, {78, 67, 77, 66, 68, 76, 84, 61, 77, 69},
        {22, 33, 23, 34, 32, 24, 16, 39, 23, 31});
  Paper(v, "passes", 4.8, 1.2, {5, 3, 6, 5, 4, 5, 6, 3, 6, 5},
        {1, 2, 2, 0, 1, 1, 4, 0, 1, 0});
  // The tactic shares of the paper's team only.
  Paper(v, ModeMetricKey("defense"), 44.0, std::nullopt,
        {34, 41, 40, 49, 46, 52, 47, 35, 43, 53}, {});
  Paper(v, ModeMetricKey("attack"), 56.0, std::nullopt,
        {66, 59, 60, 51, 54, 48, 53, 65, 57, 47}, {});
}

// Report order: wins_pct, then every count statistic in table order, each followed by
// the metrics derived from it, then the paper's two tactic shares.
std::vector<TeamMetric> Declare() {
  std::vector<TeamMetric> v = {Metric("wins_pct", "games won (%)", "% of games",
                                      "100 when the team scored more goals, else 0",
                                      Wins)};
  for (const TeamStatField& f : TeamStatFields()) {
    if (f.IsCount()) v.push_back(CountMetric(f));
    AddDerivedMetrics(f, v);
  }
  v.push_back(ModeMetric("defense", /*paper_tactic=*/true));
  v.push_back(ModeMetric("attack", /*paper_tactic=*/true));
  AttachPaperFigures(v);
  return v;
}

}  // namespace

std::string ModeMetricKey(const std::string& mode) { return "mode." + mode + "_pct"; }

std::string MetricDefinition(const TeamMetric& m, const StatsConfig& c) {
  if (m.key == "possession_pct") {
    return "the team's share of the ticks counted for a team; a tick counts for " +
           PossessionDefinitionText(c);
  }
  if (m.key == "passes") return "a pass is " + PassDefinitionText(c);
  if (m.key == "stalemates" || m.key == "fouls_and_stalemates") {
    const std::string stalemates = "stalemates " + StalemateAttributionText(c);
    return m.key == "stalemates" ? stalemates : "fouls_total + " + stalemates;
  }
  return m.definition;
}

nlohmann::ordered_json StatsDefinitionsJson(const StatsConfig& c) {
  return {
      {"possession",
       {{"rule", PossessionDefinitionName(c.possession)},
        {"definition", PossessionDefinitionText(c)}}},
      {"passes",
       {{"rule", PassDefinitionName(c.passes)}, {"definition", PassDefinitionText(c)}}},
      {"stalemates",
       {{"rule", StalemateAttributionName(c.stalemates)},
        {"definition", StalemateAttributionText(c)}}}};
}

std::string StatsDefinitionsMarkdown(const StatsConfig& c) {
  return "Statistics measured with (match conditions stats.*, engine/stats_config.h): "
         "possession " +
         PossessionDefinitionText(c) + "; passes " + PassDefinitionText(c) +
         "; stalemates " + StalemateAttributionText(c) + ".\n";
}

const std::vector<TeamMetric>& TeamMetrics() {
  static const std::vector<TeamMetric> metrics = Declare();
  return metrics;
}

std::optional<TeamMetric> FindTeamMetric(std::string_view key) {
  for (const TeamMetric& m : TeamMetrics()) {
    if (m.key == key) return m;
  }
  if (key.size() > 9 && key.substr(0, 5) == "mode." &&
      key.substr(key.size() - 4) == "_pct") {
    return ModeMetric(std::string(key.substr(5, key.size() - 9)));
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, double>> TeamMetricValues(const TeamStats& own,
                                                             const TeamStats& other) {
  std::vector<std::pair<std::string, double>> v;
  for (const TeamMetric& m : TeamMetrics()) {
    if (m.mode.empty()) v.emplace_back(m.key, m.Of(own, other));
  }
  for (const auto& [mode, share] : own.mode_share) {
    if (!mode.empty()) v.emplace_back(ModeMetricKey(mode), 100.0 * share);
  }
  return v;
}

}  // namespace pitchlab
