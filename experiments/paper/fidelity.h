// The fidelity table: how close each of our figures is to the paper's. One row per
// paper figure (each statistic of the paper's Tables 2-4 for each team, the tactic
// shares included; experiments/metrics/team_metrics.h carries the averages and the
// per-game values): the paper's average and its per-game range (min-max of its 10
// games), ours (mean with its 95% interval), whether our mean lies inside the paper's
// range (bounds included), and why not, from a committed, hand-editable notes file
// (experiments/paper/fidelity_notes.toml, read by FidelityNotesFromToml): an outside
// row without a note says "not explained yet".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/paper/paper_tables.h"

namespace pitchlab {

// Why a figure differs: the categories a note may give.
//  definition  our measure is not quite the paper's (possession, passes, stalemates)
//  rules       our referee applies a league rule the paper's games did not, or not as
//              strictly (engine/referee/RULES.md)
//  opponent    our simurosot_default differs from the simulator's default team
//  physics     our simulation differs from the SimuroSot simulator's
//  strategy    our principle strategy differs from the paper's
const std::vector<std::string>& FidelityCategories();

struct FidelityNote {
  std::string metric;    // a TeamMetric key with a paper figure, e.g. "possession_pct"
  std::string team;      // "home" (the paper's team) or "default" (the default team)
  std::string category;  // one of FidelityCategories()
  std::string evidence;  // one or more sentences: what was measured, what it shows
};

// The notes of a TOML text: an array of tables [[note]] with the keys metric, team,
// category and evidence (all required strings). `file` names the text in errors, which
// give its position, the key, the value and what is allowed (unknown metric, team or
// category; a metric without a paper figure; the same metric and team twice).
std::vector<FidelityNote> FidelityNotesFromToml(const std::string& text,
                                                const std::string& file);
// The file at `path`; throws std::runtime_error when it cannot be read.
std::vector<FidelityNote> ReadFidelityNotes(const std::string& path);

struct FidelityRow {
  std::string metric;  // the TeamMetric key
  std::string label;   // its label
  std::string team;    // "home" or "default"
  double paper_mean = 0.0;
  // The paper's per-game range; none when it gives no per-game values.
  std::optional<double> paper_min, paper_max;
  std::optional<stats::MeanSummary> ours;  // none where we do not report it
  // Our mean within [paper_min, paper_max]; none without both.
  std::optional<bool> inside;
  std::optional<FidelityNote> note;  // the note for this metric and team, if any
};

// One row per paper figure of `rows` (home, then default team), with `notes` applied.
std::vector<FidelityRow> FidelityRows(const std::vector<PaperRow>& rows,
                                      const std::vector<FidelityNote>& notes);

// "| statistic | team | paper mean | paper range | ours [95% CI] | inside? | why |".
std::string FidelityTableMarkdown(const std::vector<FidelityRow>& rows);
// [{"metric", "team", "paper": {"mean", "min", "max"}, "ours": {"mean", "ci95"},
//   "inside": bool|null, "why": {"category", "evidence"} | "not explained yet" (a row
//   outside without a note) | null (inside, no note)}, ...]
nlohmann::ordered_json FidelityTableJson(const std::vector<FidelityRow>& rows);

}  // namespace pitchlab
