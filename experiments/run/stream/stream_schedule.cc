#include "experiments/run/stream/stream_schedule.h"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <utility>

namespace pitchlab {

Schedule StreamSchedule::Build() const {
  std::vector<EntrantPtr> specs;
  for (const std::string& e : entrants)
    specs.push_back(std::make_shared<const Entrant>(Entrant{e, nullptr}));
  return Schedule(std::move(specs), encounters, pairs, seed,
                  std::make_shared<const MatchConfig>());
}

std::int64_t StreamSchedule::size() const {
  const std::int64_t all = 2 * pairs * static_cast<std::int64_t>(encounters.size());
  return games >= 0 && games < all ? games : all;
}

StreamSchedule StreamScheduleBase(const nlohmann::ordered_json& run,
                                  const std::string& pairs_key, bool with_entrants) {
  StreamSchedule s;
  auto need = [&](const std::string& key) -> const nlohmann::ordered_json& {
    if (!run.is_object() || !run.contains(key)) {
      throw std::runtime_error("the header has no 'run." + key + "'");
    }
    return run.at(key);
  };
  if (with_entrants) {
    const nlohmann::ordered_json& entrants = need("entrants");
    if (!entrants.is_array()) throw std::runtime_error("'run.entrants' is not a list");
    for (const nlohmann::ordered_json& e : entrants) {
      if (!e.is_string())
        throw std::runtime_error("'run.entrants' holds " + e.dump() + ", not a spec");
      s.entrants.push_back(e.get<std::string>());
    }
  }
  const nlohmann::ordered_json& pairs = need(pairs_key);
  if (!pairs.is_number_integer() || pairs.get<std::int64_t>() < 0) {
    throw std::runtime_error("'run." + pairs_key + "' is " + pairs.dump() +
                             ", not a number of pairs");
  }
  s.pairs = pairs.get<std::int64_t>();
  const nlohmann::ordered_json& seed = need("seed");
  if (!seed.is_number_unsigned() &&
      !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0)) {
    throw std::runtime_error("'run.seed' is " + seed.dump() + ", not a seed");
  }
  s.seed = seed.get<std::uint64_t>();
  return s;
}

std::string ScheduleDifference(const Schedule& schedule, std::int64_t games,
                               const nlohmann::ordered_json& game) {
  const std::int64_t job = game.at("job").get<std::int64_t>();
  if (job >= games) {
    return fmt::format(
        "game {} is not in the run's schedule: the header defines {} games (jobs 0 to "
        "{}); a line beyond them belongs to another run",
        job, games, games - 1);
  }
  return DescribeDifferenceFromJob(schedule.At(job), game);
}

std::optional<GameFieldDifference> DifferenceFromJob(const Job& want,
                                                     const nlohmann::ordered_json& game) {
  const std::pair<const char*, nlohmann::ordered_json> fields[] = {
      {"encounter", want.encounter}, {"pair", want.pair},        {"side", want.side},
      {"home", want.home_spec()},    {"away", want.away_spec()}, {"seed", want.seed}};
  for (const auto& [key, value] : fields) {
    if (game.at(key) != value) return GameFieldDifference{key, value};
  }
  return std::nullopt;
}

std::string DescribeDifferenceFromJob(const Job& want,
                                      const nlohmann::ordered_json& game) {
  const std::optional<GameFieldDifference> d = DifferenceFromJob(want, game);
  if (!d) return "";
  return fmt::format(
      "field '{}' is {}, the run's schedule has {} (game {} is side {} of pair {} of {} "
      "vs {}, seed {}): a game of another run or seed",
      d->field, game.at(d->field).dump(), d->wanted.dump(), want.index, want.side,
      want.pair, want.side == 0 ? want.home_spec() : want.away_spec(),
      want.side == 0 ? want.away_spec() : want.home_spec(), want.seed);
}

}  // namespace pitchlab
