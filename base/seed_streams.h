// The random streams of pitchlab, in one table. A part of the program that draws random
// numbers gets a stream of its own: Rng(SeedFor(parent, kSomeStream)) (rng.h), where
// the parent is the seed it is handed (a game's, a run's, an optimizer's). Its own
// stream, so that how many numbers one part draws never moves another's: a team that
// draws more does not change the camera noise, and a longer search does not change the
// validation seeds.
//
// THE VALUES NEVER CHANGE: every game, every tuning run and every result folder ever
// made is pinned by them (tests/base/seed_streams_test.cc states each one, so a change
// is deliberate). A new stream takes a constant that no other child of the same parent
// uses -- neither a stream below nor an index: the children of a run seed also include
// the game seeds' pair indices, encounter * 2^32 + pair (experiments/run/job.h), with
// at most 10^7 pairs. The older constants spell their owner in ASCII.
//
// Not streams, so not here: the pair index of a game seed (experiments/run/job.h) and
// the episode number of the Python environment's auto-reset (python/env_core.cc), which
// count games rather than name a part of the program.
#pragma once

#include <cstdint>

namespace pitchlab {

// ---- Children of a game's seed (engine/match.cc): one per thing a game draws from.
// The camera noise of the teams' views: Gaussian errors of every seen pose (m, rad).
inline constexpr std::uint64_t kCameraNoiseStream = 1;
// The home team's own randomness (Team::Reset), apart from the away team's, so that
// swapping one team never changes the other's draws.
inline constexpr std::uint64_t kHomeTeamStream = 2;
// The away team's own randomness (Team::Reset).
inline constexpr std::uint64_t kAwayTeamStream = 3;
// The jitter of the robots' poses placed for a restart (MatchConfig::placement_jitter,
// placement_heading_jitter), apart from the camera's, so that turning one of them on
// leaves the other's draws as they were.
inline constexpr std::uint64_t kRestartPlacementStream = 4;

// ---- Children of an optimizer's seed (OptimizerOptions::seed, optimizer/): one per
// algorithm, so that two algorithms given the same seed do not draw the same numbers.
// NLopt's own generator (nlopt::srand), optimizer/nlopt_optimizer.cc.
inline constexpr std::uint64_t kNloptStream = 0x6E6C6F7074ull;  // "nlopt"
// Random search's candidates, optimizer/random_search.cc.
inline constexpr std::uint64_t kRandomSearchStream = 0x72616E64ull;  // "rand"
// SPSA's perturbation signs, optimizer/spsa.cc.
inline constexpr std::uint64_t kSpsaStream = 0x73707361ull;  // "spsa"
// CMA-ES's samples and its restarts' start points, optimizer/cmaes.cc.
inline constexpr std::uint64_t kCmaesStream = 0x636D61ull;  // "cma"

// ---- Children of a run seed.
// The Latin hypercube of a sweep with design = "lhs" (experiments/kinds/sweep/
// sweep_points.cc), apart from the sweep's games. As a pair index it would be encounter
// 0x4C48535F, pair 0x53574545 (about 1.4e9): more pairs than any run has.
inline constexpr std::uint64_t kLhsStream = 0x4C48535F53574545ull;  // "LHS_SWEE"
// A tuning run's seed sets (experiments/tune/tune_objective.cc), one stream per phase,
// so that the seeds of the search, the re-evaluations and the validation never meet:
// search generation g plays SeedFor(SeedFor(run seed, kTuneSearchStream), g), ...
inline constexpr std::uint64_t kTuneSearchStream = 0x5EA4C4ull;
// ... re-evaluation round r of the incumbent on fresh seeds ...
inline constexpr std::uint64_t kTuneReevalStream = 0x4EE7A1ull;
// ... and the validation of the best on seeds never used in the search.
inline constexpr std::uint64_t kTuneValidationStream = 0x7A11DAull;
// The seed a tuning run hands its optimizer (experiments/tune/tune_run.cc), apart from
// the seed sets its games are played on.
inline constexpr std::uint64_t kTuneOptimizerStream = 0x0F7ull;
// Which games `pitchlab verify` plays again (experiments/run/stream/stream_verify.cc);
// its parent is the run seed unless --seed names another.
inline constexpr std::uint64_t kVerifyStream = 0x564552494659ull;  // "VERIFY"

}  // namespace pitchlab
