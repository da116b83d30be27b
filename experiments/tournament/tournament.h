// Tournaments: round robin (every pair of entrants) or gauntlet (candidates against a
// pool), `pairs` side-swapped pairs of games per encounter, on the one runner
// (experiments/run/game_run.h). In the output folder the run writes
//   games.jsonl     every game, in job order (also the checkpoint: rerun to resume)
//   replays/        job-<index>.pitchreplay of the games `keep_replays` selects
// and returns its summary (encounters and ratings) and crosstable as data, which the
// experiment runner writes (summary.json, crosstable.csv).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/match_config.h"
#include "experiments/run/job.h"
#include "experiments/run/run_context.h"
#include "experiments/tournament/encounter_tally.h"
#include "experiments/tournament/forfeit_log.h"

namespace pitchlab {

// Who plays whom; the run's seed, size, match conditions and output folder are its
// RunContext's (experiments/run/run_context.h: keep_replays needs an output folder).
struct TournamentDef {
  std::vector<std::string> entrants;  // strategy specs
  bool gauntlet = false;
  int candidates = 1;  // gauntlet: the first `candidates` entrants
  std::string anchor;  // entrant whose rating is 0 ("" = the last entrant)
  // A tournament run's folder (relative to the config's) whose standings the report
  // sets beside these (experiments/kinds/tournament/standings_compare.h); "" = none.
  // Reporting only: no game depends on it.
  std::string compare_with;
};

struct TournamentResult {
  std::vector<std::string> entrants;
  // What tables, plots and the text show for each entrant: its name= (a short name,
  // strategies/core/display_name.h), else its spec.
  std::vector<std::string> names;
  std::vector<EncounterDef> encounters;
  std::vector<EncounterTally> tallies;  // one per encounter
  std::int64_t games_played = 0;        // this invocation (the rest were resumed)
  std::int64_t games_resumed = 0;
  std::int64_t replays_kept = 0;  // games of the whole run that keep_replays selects
  ForfeitLog forfeits;            // per entrant, over the whole run
  // encounters + ratings (as `--json` prints them), and "forfeits" (ForfeitLog::Json)
  // only when some game was forfeited.
  nlohmann::ordered_json summary;
};

// Plays (or resumes) the tournament and writes its files. Throws std::invalid_argument
// for a bad definition (fewer than two entrants, a bad spec, pairs < 1, replays to keep
// without an output folder) before any game.
TournamentResult RunTournament(const TournamentDef& def, const RunContext& run);

// The anchor as tables show it: its name= when it has one, else its spec.
std::string AnchorName(const nlohmann::ordered_json& summary);
// The standings and crosstable as text, then the forfeits (if any).
std::string TournamentTable(const TournamentResult& r);
// The crosstable as CSV, one row per entrant and opponent it met, numeric columns:
// entrant,opponent,wins,draws,losses,points,games (from the entrant's side).
std::string CrosstableCsv(const TournamentResult& r);

}  // namespace pitchlab
