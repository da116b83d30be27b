// A tuning run's definition checked and written as JSON: the parts of RunTune that do
// not play (tune.h).
#pragma once

#include <nlohmann/json.hpp>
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

// TuneRunJson (tune.h) of a definition whose space and opponents are already built.
nlohmann::ordered_json TuneRunJson(const TuneDef& def, const RunContext& run,
                                   const TuneSpace& space,
                                   const std::vector<EntrantPtr>& opponents);

}  // namespace pitchlab
