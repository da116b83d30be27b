// A game line's outcome (experiments/run/stream/game_stream.h) as every reduction scores
// it.
//
// FORFEITS. A game that ended because a team could not go on (it crashed, exited, hung
// past its time limit, could not be loaded or wrote non-finite wheel commands:
// engine/match.h, Forfeit) has a "forfeit" field, {"team": "home" | "away", "tick",
// "reason"}. It counts as a LOSS for the forfeiting team and a win for the other,
// whatever the score when it ended, as cutechess and fastchess score a crash or a time
// loss; the goals are those scored up to then (so goal differences stay what was
// played). Every tally (tournaments, series, SPRT, sweeps, tuning) scores games through
// PointsFor, so they all agree.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace pitchlab {

struct GameForfeit {
  int team = 0;  // 0: the home team, 1: the away team
  std::int64_t tick = 0;
  std::string reason;
};

// The game's forfeit, or nullopt for a game played to the end.
std::optional<GameForfeit> ForfeitOf(const nlohmann::ordered_json& game);

// One team's side of a game: `team` 0 for the home team, 1 for the away team.
struct TeamOutcome {
  int goals = 0;           // its goals
  int against = 0;         // the other team's goals
  double points = 0.0;     // 1 win, 0.5 draw, 0 loss (a forfeit decides it)
  bool forfeited = false;  // this team forfeited
};
TeamOutcome OutcomeFor(const nlohmann::ordered_json& game, int team);

}  // namespace pitchlab
