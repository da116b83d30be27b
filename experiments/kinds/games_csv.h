// games.csv: the games of a run's stream (games.jsonl) as one flat table, written
// beside it in every result folder. One row per game in job order; columns job,
// encounter, pair, side, home, away, seed (the exact 64-bit integer), home_goals,
// away_goals, hash, forfeit_team, forfeit_tick, forfeit_reason (empty unless the game
// was forfeited), then every statistic of each team with its dotted path
// ("home.possession", "away.shots.on_target"). The stream stays the checkpoint: the
// header (what defines the run) is only there.
#pragma once

#include <string>

namespace pitchlab {

// The CSV text of the stream at `path` (checked as a resume checks it; a bad line ends
// the table there). Throws std::runtime_error when the file cannot be read.
std::string GamesCsv(const std::string& path);

}  // namespace pitchlab
