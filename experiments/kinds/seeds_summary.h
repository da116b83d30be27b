// `pitchlab run CONFIG --seeds 1,2,3`: the same config once per seed, each into its own
// folder OUT/seed-N (a complete run folder, resumable and extendable like any), and
// OUT/seeds.md + OUT/seeds.json side by side: per seed the headline numbers its kind
// picks (Kind::SeedsHeadline: series and SPRT W-D-L, score, Elo, goal difference;
// tournament every entrant's Elo; tuning the best value; sweep the folder), so a result
// can be seen to hold across seeds.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/kinds/experiment_runner.h"

namespace pitchlab {

struct SeedRun {
  std::uint64_t seed = 0;
  std::string folder;  // relative to the combined folder: "seed-3"
  RunOutcome outcome;
};

// seeds.json and seeds.md (deterministic: a function of the runs' summaries).
std::pair<nlohmann::ordered_json, std::string> SeedsSummary(
    const std::string& name, const Kind& kind, const std::vector<SeedRun>& runs);

}  // namespace pitchlab
