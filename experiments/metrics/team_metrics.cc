#include "experiments/metrics/team_metrics.h"

#include "engine/referee/call.h"

namespace pitchlab {
namespace {

using Self = const TeamMetric&;
using Stats = const TeamStats&;

double Wins(Self, Stats own, Stats other) { return own.goals > other.goals ? 100.0 : 0.0; }
double Goals(Self, Stats s, Stats) { return s.goals; }
double OwnGoals(Self, Stats s, Stats) { return s.own_goals; }
double Disallowed(Self, Stats s, Stats) { return s.disallowed_goals; }
double Fouls(Self, Stats s, Stats) { return s.TotalFouls(); }
double FoulsOfKind(Self m, Stats s, Stats) { return s.fouls[m.foul_kind]; }
double Stalemates(Self, Stats s, Stats) { return s.stalemates; }
double FoulsAndStalemates(Self, Stats s, Stats) { return s.TotalFouls() + s.stalemates; }
double Possession(Self, Stats s, Stats) { return 100.0 * s.possession; }
double Passes(Self, Stats s, Stats) { return s.passes; }
double Shots(Self, Stats s, Stats) { return s.shots; }
double ModeShare(Self m, Stats s, Stats) {
  const auto it = s.mode_share.find(m.mode);
  return it == s.mode_share.end() ? 0.0 : 100.0 * it->second;
}

// A tactic share; the paper's two tactics are named as the paper names them.
TeamMetric ModeMetric(const std::string& mode, std::optional<double> paper_home = {}) {
  return {ModeMetricKey(mode),
          paper_home ? "time in " + mode + " tactic (%)" : "time in mode '" + mode + "' (%)",
          "% of the game",
          "share of the ticks in which the team reported the mode '" + mode + "'",
          paper_home,
          std::nullopt,
          mode,
          0,
          ModeShare,
          {},
          {}};
}

TeamMetric Count(std::string key, std::string label, std::string definition,
                 std::optional<double> home, std::optional<double> away,
                 double (*value)(Self, Stats, Stats)) {
  return {std::move(key), std::move(label), "per game", std::move(definition), home, away, "",
          0, value, {}, {}};
}

// The paper's per-game values (games 1..10; Tables 2-4), averaging to its figures.
void PaperGames(std::vector<TeamMetric>& v, const std::string& key,
                std::vector<double> home, std::vector<double> away) {
  for (TeamMetric& m : v) {
    if (m.key == key) {
      m.paper_home_games = std::move(home);
      m.paper_away_games = std::move(away);
      return;
    }
  }
}

void AddPaperGames(std::vector<TeamMetric>& v) {
  // "won all 10" (Table 2): a win is 100, a loss 0.
  PaperGames(v, "wins_pct", std::vector<double>(10, 100.0), std::vector<double>(10, 0.0));
  PaperGames(v, "goals", {3, 3, 2, 2, 3, 4, 4, 3, 4, 2}, {2, 1, 0, 1, 1, 2, 2, 1, 0, 0});
  PaperGames(v, "passes", {5, 3, 6, 5, 4, 5, 6, 3, 6, 5}, {1, 2, 2, 0, 1, 1, 4, 0, 1, 0});
  PaperGames(v, "possession_pct", {78, 67, 77, 66, 68, 76, 84, 61, 77, 69},
             {22, 33, 23, 34, 32, 24, 16, 39, 23, 31});
  PaperGames(v, "fouls_and_stalemates", {2, 1, 2, 1, 4, 2, 2, 0, 3, 1},
             {11, 7, 8, 5, 12, 8, 7, 13, 8, 8});
  PaperGames(v, "own_goals", {1, 1, 0, 1, 0, 2, 1, 0, 0, 0}, {1, 0, 2, 0, 0, 2, 0, 0, 0, 0});
  PaperGames(v, "disallowed_goals", {1, 1, 1, 1, 2, 1, 1, 0, 1, 0},
             {2, 0, 2, 0, 0, 0, 1, 2, 1, 0});
  PaperGames(v, ModeMetricKey("defense"), {34, 41, 40, 49, 46, 52, 47, 35, 43, 53}, {});
  PaperGames(v, ModeMetricKey("attack"), {66, 59, 60, 51, 54, 48, 53, 65, 57, 47}, {});
}

std::vector<TeamMetric> Declare() {
  std::vector<TeamMetric> v = {
      {"wins_pct", "games won (%)", "% of games", "100 when the team scored more goals, else 0",
       100.0, 0.0, "", 0, Wins, {}, {}},
      Count("goals", "goals scored",
            "goals credited to the team, the opponents' own goals included", 3.0, 1.0, Goals),
      Count("own_goals", "own goals", "goals the team put into its own net", 0.6, 0.5,
            OwnGoals),
      Count("disallowed_goals", "disallowed goals",
            "goals the team would have scored, disallowed for its own foul", 0.9, 0.8,
            Disallowed),
      Count("fouls_total", "fouls", "fouls of every kind called against the team", {}, {},
            Fouls)};
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const std::string kind = FoulKindName(static_cast<FoulKind>(k));
    TeamMetric m = Count("fouls." + kind, "fouls: " + kind,
                         "'" + kind + "' fouls called against the team", {}, {}, FoulsOfKind);
    m.foul_kind = k;
    v.push_back(m);
  }
  v.push_back(Count("stalemates", "stalemates",
                    "stalemates charged to the team (by default: its robots pinned the "
                    "ball when it was called)",
                    {}, {}, Stalemates));
  v.push_back(Count("fouls_and_stalemates", "fouls and stalemates",
                    "fouls_total + stalemates: the paper's 'fouls and stalemates'", 1.8, 8.7,
                    FoulsAndStalemates));
  v.push_back({"possession_pct", "ball possession (%)", "% of counted ticks",
               "the team's share of the ticks counted for a team (by default: it controls "
               "the ball, or did last)",
               72.3, 27.7, "", 0, Possession, {}, {}});
  v.push_back(Count("passes", "successful passes",
                    "a teammate takes the ball after it travelled the pass distance (by "
                    "default: takes control of it)",
                    4.8, 1.2, Passes));
  v.push_back(Count("shots", "shots on goal",
                    "released balls on a path into the opponents' goal, confirmed", {}, {},
                    Shots));
  v.push_back(ModeMetric("defense", 44.0));
  v.push_back(ModeMetric("attack", 56.0));
  AddPaperGames(v);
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
  return {{"possession",
           {{"rule", PossessionDefinitionName(c.possession)},
            {"definition", PossessionDefinitionText(c)}}},
          {"passes", {{"rule", PassDefinitionName(c.passes)}, {"definition", PassDefinitionText(c)}}},
          {"stalemates",
           {{"rule", StalemateAttributionName(c.stalemates)},
            {"definition", StalemateAttributionText(c)}}}};
}

std::string StatsDefinitionsMarkdown(const StatsConfig& c) {
  return "Statistics measured with (match conditions stats.*, engine/stats_config.h): "
         "possession " + PossessionDefinitionText(c) + "; passes " + PassDefinitionText(c) +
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
  if (key.size() > 9 && key.substr(0, 5) == "mode." && key.substr(key.size() - 4) == "_pct") {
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
