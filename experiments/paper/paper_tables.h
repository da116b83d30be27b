// The paper's Tables 2-4 (strategies/principle/README.md) beside our measurements: the
// one paper module. Its rows are the metrics of experiments/metrics/team_metrics.h that
// carry a paper figure, in the table's order; "a" is the side of the paper's team
// (principle, the paper's "home"), "b" the default team's. Ours come either from games
// (mean with a Student-t 95% interval over games: `pitchlab match`) or from an
// encounter's pair statistics (experiments/tournament/encounter_stats.h: the series
// kind), so both reports print the same rows the same way.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/metrics/team_metrics.h"
#include "experiments/metrics/team_stats_json.h"
#include "experiments/stats/intervals.h"

namespace pitchlab {

struct PaperRow {
  TeamMetric metric;  // its paper_home / paper_away are the paper's figures
  // Ours; none where a team does not report the metric (a tactic share of a team
  // without that mode).
  std::optional<stats::MeanSummary> a, b;
};

// Over games: games[g][0] is the paper's team's side. Throws std::invalid_argument for
// no games.
std::vector<PaperRow> PaperRowsOfGames(const std::vector<GameStats>& games);
// From EncounterStats::Json (a = the paper's team); `pairs` of it behind each mean.
std::vector<PaperRow> PaperRowsOfEncounter(const nlohmann::ordered_json& encounter);

// A text table (for the console), a Markdown table (summary.md) and JSON
// ({metric: {"label", "paper": [home, away], "a": {"mean", "ci95"}, "b": ...}}).
std::string PaperTableText(const std::vector<PaperRow>& rows, const std::string& a_label,
                           const std::string& b_label);
std::string PaperTableMarkdown(const std::vector<PaperRow>& rows,
                               const std::string& a_label, const std::string& b_label);
nlohmann::ordered_json PaperTableJson(const std::vector<PaperRow>& rows);

// True when a series is the paper's pairing: a's strategy is `principle` and b's is
// `simurosot_default` (parameters aside).
bool IsPaperPairing(const std::string& a_spec, const std::string& b_spec);

}  // namespace pitchlab
