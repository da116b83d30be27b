#include "experiments/report/paper_tables.h"

#include <cmath>

#include "experiments/report/markdown.h"

namespace pitchlab {

const std::vector<PaperReferenceRow>& PaperReferenceRows() {
  static const std::vector<PaperReferenceRow> rows = {
      {"goals", "goals scored", 3.0, 1.0},
      {"passes", "successful passes", 4.8, 1.2},
      {"possession_pct", "ball possession (%)", 72.3, 27.7},
      {"fouls_and_stalemates", "fouls and stalemates", 1.8, 8.7},
      {"own_goals", "own goals", 0.6, 0.5},
      {"disallowed_goals", "disallowed goals", 0.9, 0.8},
      {"mode.defense_pct", "time in defense tactic (%)", 44.0, NAN},
      {"mode.attack_pct", "time in attack tactic (%)", 56.0, NAN},
  };
  return rows;
}

std::string PaperReplicationMarkdown(const nlohmann::ordered_json& encounter) {
  const auto& st = encounter.at("stats");
  std::vector<std::vector<std::string>> rows;
  auto ours = [&](const char* side, const std::string& stat) {
    const auto& team = st.at(side);
    return team.contains(stat) ? WithInterval(team[stat]) : std::string("n/a");
  };
  for (const PaperReferenceRow& r : PaperReferenceRows()) {
    rows.push_back({r.label, Fixed2(r.home), ours("a", r.stat), Fixed2(r.away),
                    std::isnan(r.away) ? std::string("n/a") : ours("b", r.stat)});
  }
  return MarkdownTable({"per game", "paper: home", "ours: home [95% CI]",
                        "paper: default team", "ours: default team [95% CI]"},
                       rows);
}

}  // namespace pitchlab
