#include "experiments/kinds/series/series_console.h"

#include <fmt/format.h>

#include <optional>

#include "experiments/metrics/team_metrics.h"
#include "experiments/paper/paper_tables.h"
#include "experiments/tournament/series_summary.h"
#include "strategies/core/display_name.h"

namespace pitchlab {
namespace {

// The paper's Tables 2-4 beside ours: asked for, or the paper's own pairing.
std::optional<std::vector<PaperRow>> Paper(const SeriesConsole& c) {
  if (!c.section.compare_paper && !IsPaperPairing(c.section.home, c.section.away)) {
    return std::nullopt;
  }
  return PaperRowsOfGames(c.games.stats);
}

}  // namespace

std::string SeriesConsoleText(const SeriesConsole& c) {
  const SeriesSection& s = c.section;
  const std::size_t games = c.games.lines.size();
  std::string out = fmt::format(
      "{} vs {}: {} game(s) of {} min, seed {} (side-swapped pairs: {} at home in even "
      "games)\n",
      s.home, s.away, games, c.run.minutes, c.run.seed, s.home);
  out += SeriesTable(Summarize(c.games.stats), DisplayName(s.home), DisplayName(s.away));
  if (const auto paper = Paper(c)) {
    out += fmt::format(
               "\nThe paper's Tables 2-4 (10 games of 5 min) beside ours ({} games):\n",
               games) +
           PaperTableText(*paper, s.home + " (ours)", s.away + " (ours)");
  }
  if (games == 1) {
    out += "match hash " + c.games.lines.front()["hash"].get<std::string>() + "\n";
  }
  if (!c.games.forfeits.empty()) out += c.games.forfeits.Text({s.home, s.away});
  if (!s.replay.empty()) {
    out +=
        c.games.lines.front().contains("forfeit")
            ? "game 1 was forfeited: no replay written (a forfeited game is not played "
              "again)\n"
            : "replay of game 1 written to " + s.replay + "\n";
  }
  if (c.replays_selected > 0) {
    out += fmt::format(
        "replays of {} game(s) selected by '{}' written to {}/job-<game index from "
        "0>.pitchreplay\n",
        c.replays_selected, c.run.keep_replays.text(), c.run.ReplayFolder());
  }
  return out;
}

nlohmann::ordered_json SeriesConsoleJson(const SeriesConsole& c) {
  const SeriesSection& s = c.section;
  nlohmann::ordered_json out;
  out["home"] = s.home;
  out["away"] = s.away;
  out["minutes"] = c.run.minutes;
  out["stats_definitions"] = StatsDefinitionsJson(c.run.match.stats);
  nlohmann::ordered_json games = nlohmann::ordered_json::array();
  for (const nlohmann::ordered_json& line : c.games.lines) {
    nlohmann::ordered_json g;
    for (const char* key :
         {"job", "side", "home", "away", "seed", "score", "stats", "hash"}) {
      g[key] = line[key];
    }
    if (line.contains("forfeit")) g["forfeit"] = line["forfeit"];
    games.push_back(g);
  }
  out["games"] = games;
  out["summary"] = SummaryJson(Summarize(c.games.stats));
  if (!c.games.forfeits.empty())
    out["forfeits"] = c.games.forfeits.Json({s.home, s.away});
  if (const auto paper = Paper(c)) out["paper_comparison"] = PaperTableJson(*paper);
  return out;
}

}  // namespace pitchlab
