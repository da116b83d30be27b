#include "experiments/run/job.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "base/rng.h"
#include "strategies/core/display_name.h"

namespace pitchlab {

EntrantPtr MakeEntrant(const std::string& spec, const std::string& base_dir) {
  // A name= is a label (strategies/core/display_name.h): the game records the spec
  // without it.
  return std::make_shared<const Entrant>(
      Entrant{WithoutDisplayName(spec), DefineStrategy(spec, base_dir)});
}

EntrantPtr MakeEntrant(StrategyDef def) {
  std::string spec = def.canonical;
  return std::make_shared<const Entrant>(
      Entrant{std::move(spec), std::make_shared<const StrategyDef>(std::move(def))});
}

std::vector<EntrantPtr> MakeEntrants(const std::vector<std::string>& specs,
                                     const std::string& base_dir) {
  std::vector<EntrantPtr> out;
  out.reserve(specs.size());
  for (const std::string& s : specs) out.push_back(MakeEntrant(s, base_dir));
  return out;
}

std::string DuplicateEntrantError(const std::vector<EntrantPtr>& entrants) {
  for (std::size_t i = 0; i < entrants.size(); ++i) {
    for (std::size_t j = i + 1; j < entrants.size(); ++j) {
      const bool same_text = entrants[i]->spec == entrants[j]->spec;
      if (!same_text && entrants[i]->def->resolved != entrants[j]->def->resolved)
        continue;
      return fmt::format(
          "entrants {} and {} ('{}'{}) are the same team; every entrant must differ",
          i + 1, j + 1, entrants[i]->spec,
          same_text ? std::string()
                    : " and '" + entrants[j]->spec + "', which resolve alike");
    }
  }
  return "";
}

std::vector<EncounterDef> RoundRobin(int entrants) {
  std::vector<EncounterDef> out;
  for (int i = 0; i < entrants; ++i) {
    for (int j = i + 1; j < entrants; ++j) out.push_back({i, j, nullptr});
  }
  return out;
}

std::vector<EncounterDef> Gauntlet(int entrants, int candidates) {
  if (candidates < 1 || candidates >= entrants) {
    throw std::invalid_argument(
        "gauntlet: needs at least one candidate and one pool entrant; got " +
        std::to_string(candidates) + " candidate(s) among " + std::to_string(entrants) +
        " entrants");
  }
  std::vector<EncounterDef> out;
  for (int c = 0; c < candidates; ++c) {
    for (int p = candidates; p < entrants; ++p) out.push_back({c, p, nullptr});
  }
  return out;
}

std::uint64_t PairIndex(int a, int b, std::int64_t pair) {
  const std::uint64_t lo = static_cast<std::uint64_t>(std::min(a, b));
  const std::uint64_t hi = static_cast<std::uint64_t>(std::max(a, b));
  // A team against itself (the bench's self-pairings) is numbered apart, from 2^31 on.
  const std::uint64_t encounter =
      lo == hi ? (std::uint64_t{1} << 31) + lo : hi * (hi - 1) / 2 + lo;
  return (encounter << 32) | static_cast<std::uint64_t>(pair);
}

Schedule::Schedule(std::vector<EntrantPtr> entrants, std::vector<EncounterDef> encounters,
                   std::int64_t pairs, std::uint64_t run_seed,
                   std::shared_ptr<const MatchConfig> match)
    : entrants_(std::move(entrants)),
      encounters_(std::move(encounters)),
      pairs_(pairs),
      run_seed_(run_seed),
      match_(std::move(match)) {
  for (const EncounterDef& e : encounters_) {
    if (e.a < 0 || e.b < 0 || e.a >= static_cast<int>(entrants_.size()) ||
        e.b >= static_cast<int>(entrants_.size())) {
      throw std::invalid_argument(
          "schedule: encounter names an entrant that does not exist");
    }
  }
  std::set<std::pair<int, int>> pairs_of_entrants;
  for (const EncounterDef& e : encounters_) {
    if (!pairs_of_entrants.emplace(std::min(e.a, e.b), std::max(e.a, e.b)).second) {
      throw std::invalid_argument(fmt::format(
          "schedule: two encounters pair entrants {} and {} (they would share seeds)",
          e.a, e.b));
    }
  }
  if (entrants_.size() > static_cast<std::size_t>(kMaxScheduleEntrants)) {
    throw std::invalid_argument(
        fmt::format("schedule: at most {} entrants (pair indices number their encounters "
                    "below 2^31)",
                    kMaxScheduleEntrants));
  }
  if (pairs_ < 0) throw std::invalid_argument("schedule: pairs must be >= 0");
  if (pairs_ > kMaxEncounterPairs) {
    throw std::invalid_argument(
        fmt::format("schedule: at most {} pairs per encounter", kMaxEncounterPairs));
  }
  if (match_ == nullptr) throw std::invalid_argument("schedule: no match config");
}

Job Schedule::At(std::int64_t index) const {
  if (index < 0 || index >= size()) {
    throw std::out_of_range("schedule: no job " + std::to_string(index));
  }
  const std::int64_t encounters = static_cast<std::int64_t>(encounters_.size());
  const std::int64_t pair_index = index / 2;  // = pair * encounters + encounter (order)
  Job j;
  j.index = index;
  j.pair = pair_index / encounters;
  j.encounter = static_cast<int>(pair_index % encounters);
  j.side = static_cast<int>(index % 2);
  const EncounterDef& e = encounters_[static_cast<std::size_t>(j.encounter)];
  j.seed = SeedFor(run_seed_, PairIndex(e.a, e.b, j.pair));
  j.home = entrants_[static_cast<std::size_t>(j.side == 0 ? e.a : e.b)];
  j.away = entrants_[static_cast<std::size_t>(j.side == 0 ? e.b : e.a)];
  j.match = e.match != nullptr ? e.match : match_;
  return j;
}

}  // namespace pitchlab
