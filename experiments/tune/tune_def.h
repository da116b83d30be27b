// A tuning run's definition checked and written as JSON: the parts of RunTune that do
// not play (tune.h).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/run/job.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_space.h"

namespace pitchlab {

// The most champions a hall of fame may keep (tune.h).
inline constexpr std::int64_t kMaxHallOfFame = 1000;
// The largest hall_of_fame_weight (config key and --hall-of-fame-weight: (0, 1e6]).
inline constexpr double kMaxHallOfFameWeight = 1e6;

// Throws std::invalid_argument naming the field for a value out of range (opponents and
// weights, hall of fame, budget, pairs, racing, validation, threads, population, match,
// SPRT).
void CheckTuneDef(const TuneDef& def, const RunContext& run);

// THE SMALLEST BUDGET (the one rule; experiments/README.md, budget_games). A budget
// pays for the search's games: every candidate evaluation plays C games (C = 2 x pairs
// x opponents) and every generation re-evaluates the incumbent and the leader on fresh
// seeds, R games each (R = 2 x reeval pairs x opponents). One step of the algorithm asks
// S candidates at once (Optimizer::StepCandidates: CMA-ES its population, SPSA 2, random
// and grid their batch, NLopt 1), so one generation costs S x C + 2 x R games. The
// smallest meaningful budget is the one whose search compares two candidates of its
// own: one generation when S >= 2, two generations when the algorithm asks one at a
// time (S = 1):
//   minimum = generations x (S x C + 2 x R),  generations = S >= 2 ? 1 : 2.
// It depends on the algorithm and its options, the pairs, the re-evaluation pairs and
// the number of opponents, never on the budget itself, so the number the error asks for
// is the number that runs. The hall of fame's champions join from generation 1 on and
// are not counted (a generation they make too dear ends the search instead).
struct TuneBudgetFloor {
  std::int64_t step_candidates = 0;  // S
  std::int64_t generations = 0;      // 1 (S >= 2) or 2 (S = 1)
  std::int64_t pairs = 0, reeval_pairs = 0, opponents = 0;
  std::int64_t candidate_games = 0;   // C = 2 x pairs x opponents
  std::int64_t reeval_games = 0;      // R = 2 x reeval_pairs x opponents
  std::int64_t generation_games = 0;  // S x C + 2 x R
  std::int64_t minimum = 0;           // generations x generation_games
  // "48 = 1 generation x (4 candidates x 8 games + 2 re-evaluations x 8 games), ..."
  std::string Explain() const;
};
// The rule above, computed in this one place (reeval_pairs > 0: the run's value).
TuneBudgetFloor MinimumTuneBudget(std::int64_t step_candidates, std::int64_t pairs,
                                  std::int64_t reeval_pairs, std::int64_t opponents);
// Throws std::invalid_argument "budget_games: ..." with Explain() when `budget` is below
// floor.minimum; `algorithm` names where S comes from.
void CheckTuneBudget(std::int64_t budget, const TuneBudgetFloor& floor,
                     const std::string& algorithm);

// TuneRunJson (tune.h) of a definition whose space and opponents are already built.
nlohmann::ordered_json TuneRunJson(const TuneDef& def, const RunContext& run,
                                   const TuneSpace& space,
                                   const std::vector<EntrantPtr>& opponents);

}  // namespace pitchlab
