// `pitchlab check --strategy SPEC`: the conformance checks every built-in team passes
// (tests/strategies/conformance_*_test.cc), run on any spec -- a user's plugin or
// SimuroSot library above all -- plus a short match report that flags what looks wrong
// beside a built-in reference team playing the same games.
//
// The games are played by the one runner under the seed contract (experiments/run/
// job.h): the checked spec and the opponent are the two entrants of a two-entrant
// schedule with run seed `seed`, so game k of `pitchlab check --strategy X --opponent O
// --games G --minutes M --seed S` is game k of `pitchlab match --home X --away O --games
// G --minutes M --seed S` (the same match hash), and a game it flags can be played again,
// kept and viewed there. The reference plays the same seeds as `pitchlab match --home
// REFERENCE --away O`. The teams are audited (AuditedTeam, through Job::audit), which
// changes no game.
//
// Fails (exit 1): a command not finite or beyond the view's wheel-speed limit, a label
// outside the team's declared names, declared label names empty or repeated, the same
// seed playing a different game, a forfeit. Warns: fouls per game far above the
// reference's (over kFoulFactor times it and kFoulMargin more), a robot that moves less
// than kStillDistance in all the games, a team that never reports a label it declares.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pitchlab {

struct CheckOptions {
  std::string spec;
  // The paper's opponent: against chaser, whose robots crowd their own goal area, the
  // reference itself fouls dozens of times a game (the penalties it then pushes into the
  // goalkeeper), which would make any team's fouls look few.
  std::string opponent = "simurosot_default";
  std::string reference = "principle";  // the built-in team it is compared with
  int games = 4;                        // alternately at home and away
  double minutes = 2.0;                 // per game
  std::uint64_t seed = 1;               // the run seed (the seed contract above)
};

inline constexpr double kFoulFactor = 3.0;
inline constexpr double kFoulMargin = 3.0;     // (fouls per game)
inline constexpr double kStillDistance = 0.5;  // (m over all the games)

struct CheckReport {
  std::string text;  // the whole report, as printed
  std::vector<std::string> failures;
  std::vector<std::string> warnings;
  double fouls_per_game = 0.0;
  double reference_fouls_per_game = 0.0;
  // The match hashes of the checked team's games and of the reference's, in game order.
  std::vector<std::uint64_t> hashes, reference_hashes;
};

// Throws std::invalid_argument for a spec that does not resolve.
CheckReport CheckStrategy(const CheckOptions& options);

}  // namespace pitchlab
