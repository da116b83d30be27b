// Which games of a run keep their replay (`--keep-replays SEL`, `keep_replays = "SEL"`).
//
// A selection is a small boolean expression over a game's job index and its outcome:
//   SEL  := ALT { ',' ALT }        a game is kept when any alternative holds (OR)
//   ALT  := TERM { '+' TERM }      ... and an alternative holds when all its terms do
//   (AND) TERM := all | none             every game / no game
//         | first:N                the first N jobs of the run (job index < N), N >= 0
//         | jobs:I[,J...]          the listed job indices (numbers after a comma that
//                                  follow a jobs: term extend its list)
//         | goals                  at least one goal counted (either team)
//         | own_goals              at least one own goal (either team)
//         | fouls                  at least one foul called (either team)
//         | disallowed             at least one disallowed goal (either team)
//         | draws                  the score is level at the end
// Spaces around terms are ignored; "" means none. Examples: "first:5",
// "own_goals,jobs:3,17" (every game with an own goal, and jobs 3 and 17),
// "goals+first:100" (games with a goal among the first 100).
//
// A selection is a pure function of (job index, outcome), so a run keeps the same
// replays whatever its thread count, and a game is re-played with recording on only
// once its outcome says it is wanted (every game is reproducible from its job).
//
// A FORFEITED game (experiments/run/game_outcome.h) is never selected, whatever the
// selection says: a forfeit may come from the wall clock (a time-out) or from a library
// that does not replay the same way, so playing it again could not be checked against
// its hash. Summaries list forfeits, and say that they keep no replay.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/match.h"

namespace pitchlab {

// The outcome facts a selection may look at, totals over both teams.
struct GameFacts {
  int goals = 0;
  int own_goals = 0;
  int fouls = 0;
  int disallowed_goals = 0;
  bool draw = false;
  bool forfeit = false;  // a team forfeited: never selected
};

GameFacts FactsOf(const MatchResult& result);
// From a game line of a stream (experiments/run/stream/game_stream.h): "score" and
// "stats.{home,away}.{own_goals,fouls_total,disallowed_goals}" and "forfeit".
GameFacts FactsOf(const nlohmann::ordered_json& game);

class ReplaySelection {
 public:
  enum class Kind {
    kAll,
    kNone,
    kFirst,
    kJobs,
    kGoals,
    kOwnGoals,
    kFouls,
    kDisallowed,
    kDraws
  };
  struct Term {
    Kind kind = Kind::kNone;
    std::int64_t first = 0;          // kFirst: N
    std::vector<std::int64_t> jobs;  // kJobs: sorted, unique
  };

  // Selects nothing.
  ReplaySelection() = default;
  // Throws std::invalid_argument naming the bad term, why, and the allowed terms.
  static ReplaySelection Parse(const std::string& text);

  // True when no game can ever be selected (e.g. "" or "none").
  bool SelectsNothing() const;
  // Whether game `job_index` with outcome `facts` is kept (never when forfeited).
  bool Selects(std::int64_t job_index, const GameFacts& facts) const;
  // The decision when only the job is known: true/false when the outcome cannot change
  // it (e.g. "first:10"), nullopt when it depends on the outcome. Lets the runner
  // record a replay in the first play rather than play the game twice.
  std::optional<bool> SelectsBeforePlay(std::int64_t job_index) const;
  // The canonical text (terms as parsed, job lists sorted); Parse(text()) is equal.
  std::string text() const;

 private:
  // OR of ANDs.
  std::vector<std::vector<Term>> alternatives_;
};

}  // namespace pitchlab
