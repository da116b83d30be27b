// The kinds by name (kind.h): a function-local map, filled by each kind's registration
// at static initialization, read-only afterwards.
#include <stdexcept>

#include "experiments/kinds/kind.h"
#include "experiments/kinds/seeds_tables.h"

namespace pitchlab {
namespace {

std::map<std::string, std::unique_ptr<Kind>, std::less<>>& Registry() {
  static std::map<std::string, std::unique_ptr<Kind>, std::less<>> kinds;
  return kinds;
}

}  // namespace

nlohmann::ordered_json Kind::SeedsJson(const KindSection&, std::uint64_t seed) const {
  return {{"run_seed", seed},
          {"game_seeds",
           "pair p of the encounter between entrants a < b plays with SeedFor(run_seed, "
           "(b(b-1)/2 + a) * 2^32 + p) (experiments/run/job.h); every game's seed is in "
           "games.jsonl"}};
}

nlohmann::ordered_json Kind::SeedsHeadline(const nlohmann::ordered_json&) const {
  return nlohmann::ordered_json::object();
}

std::string Kind::SeedsTable(const std::vector<SeedHeadline>& runs) const {
  return ValueSeedsTable(runs, "result");
}

bool RegisterKind(std::unique_ptr<Kind> kind) {
  const std::string name(kind->name());
  if (!Registry().emplace(name, std::move(kind)).second) {
    throw std::logic_error("experiment kind '" + name + "' is registered twice");
  }
  return true;
}

const Kind* FindKind(std::string_view name) {
  const auto it = Registry().find(name);
  return it == Registry().end() ? nullptr : it->second.get();
}

std::optional<StreamSchedule> StreamScheduleOfAnyKind(
    const nlohmann::ordered_json& run, const nlohmann::ordered_json* first_game) {
  for (const auto& [name, kind] : Registry()) {
    if (std::optional<StreamSchedule> s = kind->StreamScheduleOf(run, first_game))
      return s;
  }
  return std::nullopt;
}

std::optional<StreamReplayReport> ReplayStreamOfAnyKind(
    const nlohmann::ordered_json& run, const std::string& path,
    const StreamReplayOptions& options) {
  for (const auto& [name, kind] : Registry()) {
    if (std::optional<StreamReplayReport> r = kind->ReplayStream(run, path, options))
      return r;
  }
  return std::nullopt;
}

std::vector<const Kind*> Kinds() {
  std::vector<const Kind*> out;
  for (const auto& [name, kind] : Registry()) out.push_back(kind.get());
  return out;
}

std::vector<std::string> KindNames() {
  std::vector<std::string> out;
  for (const auto& [name, kind] : Registry()) out.push_back(name);
  return out;
}

}  // namespace pitchlab
