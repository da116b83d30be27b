// The tables of seeds.md (`pitchlab run --seeds`) that several kinds share: a kind picks
// its headline numbers and its table (Kind::SeedsHeadline, Kind::SeedsTable).
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/kinds/kind.h"

namespace pitchlab {

// The keys of `from` among `keys`, in that order.
nlohmann::ordered_json PickKeys(const nlohmann::ordered_json& from,
                                std::initializer_list<const char*> keys);
// An encounter's headline (games, W-D-L, score, Elo, goal difference, with intervals).
nlohmann::ordered_json EncounterHeadline(const nlohmann::ordered_json& encounter);
// "[seed-3](seed-3/summary.md)".
std::string FolderLink(const SeedHeadline& run);
// A row per seed: W-D-L, score, Elo, goal difference (and an SPRT's result).
std::string EncounterSeedsTable(const std::vector<SeedHeadline>& runs);
// A row per seed: `label` is the headline's "value" with its "ci95".
std::string ValueSeedsTable(const std::vector<SeedHeadline>& runs,
                            const std::string& label);

}  // namespace pitchlab
