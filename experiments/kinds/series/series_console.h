// The console report of a series, as `pitchlab match` prints it: the games' per-team
// statistics (mean ± sd over games), the paper's Tables 2-4 beside ours when asked or
// for the paper's own pairing (principle vs simurosot_default), the match hash of a
// single game, forfeits and replays; with --json one object
//   {"home", "away", "minutes", "stats_definitions", "games": [{"job", "side", "home",
//    "away", "seed", "score", "stats", "hash", "forfeit"?}], "summary",
//    "forfeits"?, "paper_comparison"?}
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/kinds/series/series_section.h"
#include "experiments/metrics/team_stats_json.h"
#include "experiments/run/job.h"
#include "experiments/run/run_context.h"
#include "experiments/tournament/forfeit_log.h"

namespace pitchlab {

// The games as the report needs them, in job order.
struct SeriesGames {
  std::vector<nlohmann::ordered_json> lines;  // the stream's game lines
  std::vector<GameStats> stats;               // [0] = the home spec's, [1] = the away's
  ForfeitLog forfeits;                        // entrant 0 = the home spec
  void Add(const Job& job, const nlohmann::ordered_json& line, GameStats s) {
    lines.push_back(line);
    forfeits.Add(job, line, job.side, 1 - job.side);
    stats.push_back(std::move(s));
  }
};

struct SeriesConsole {
  const SeriesSection& section;
  const RunContext& run;
  std::int64_t replays_selected = 0;  // games whose replays were kept
  const SeriesGames& games;
};

std::string SeriesConsoleText(const SeriesConsole& c);
nlohmann::ordered_json SeriesConsoleJson(const SeriesConsole& c);

}  // namespace pitchlab
