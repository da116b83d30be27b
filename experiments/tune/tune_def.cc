// The checks and the JSON form of a tuning run's definition (tune_def.h).
#include "experiments/tune/tune_def.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/json_error.h"
#include "engine/match_config_json.h"
#include "experiments/stats/sprt.h"
#include "strategies/core/registry.h"
#include "strategies/core/spec.h"

namespace pitchlab {

void CheckTuneDef(const TuneDef& d, const RunContext& run) {
  const auto bad = [](const std::string& m) { throw std::invalid_argument(m); };
  if (d.opponents.empty()) bad("against: no opponent; give at least one spec");
  for (const TuneOpponent& o : d.opponents) {
    if (!(o.weight > 0.0) || !std::isfinite(o.weight)) {
      bad(fmt::format("against: weight of '{}' is {}; allowed: a positive finite number",
                      o.spec, o.weight));
    }
  }
  if (d.hall_of_fame < 0 || d.hall_of_fame > kMaxHallOfFame) {
    bad(fmt::format("hall_of_fame: must be a whole number in [0, {}] (0 = off), got {}",
                    kMaxHallOfFame, d.hall_of_fame));
  }
  if (!(d.hall_of_fame_weight > 0.0) || !std::isfinite(d.hall_of_fame_weight)) {
    bad(fmt::format("hall_of_fame_weight: must be a positive finite number, got {}",
                    d.hall_of_fame_weight));
  }
  if (d.budget_games < 1)
    bad("budget_games: must be >= 1, got " + std::to_string(d.budget_games));
  if (run.pairs < 1) {
    bad("pairs_per_candidate: must be >= 1, got " + std::to_string(run.pairs));
  }
  if (d.reeval_pairs < 0) bad("reeval_pairs: must be >= 0 (0 = pairs_per_candidate)");
  if (d.validation_pairs < 0) bad("validation_pairs: must be >= 0 (0 = no validation)");
  if (d.validation_pairs == 1)
    bad("validation_pairs: must be 0 or >= 2 (an interval needs two pairs)");
  if (d.race_round_pairs < 1) bad("race_round_pairs: must be >= 1");
  if (!(d.race_z >= 0.0) || !std::isfinite(d.race_z))
    bad("race_z: must be a finite number >= 0");
  if (run.threads < 0) bad("threads: must be >= 0 (0 = all cores)");
  if (d.population < 0) bad("population: must be >= 0 (0 = the algorithm's default)");
  ValidateMatchConfig(run.match);
  stats::ValidateSprtConfig({d.sprt_elo0, d.sprt_elo1, d.sprt_alpha, d.sprt_beta});
}

TuneBudgetFloor MinimumTuneBudget(std::int64_t step_candidates, std::int64_t pairs,
                                  std::int64_t reeval_pairs, std::int64_t opponents) {
  TuneBudgetFloor f;
  f.step_candidates = std::max<std::int64_t>(1, step_candidates);
  f.generations = f.step_candidates >= 2 ? 1 : 2;
  f.pairs = pairs;
  f.reeval_pairs = reeval_pairs;
  f.opponents = opponents;
  f.candidate_games = 2 * pairs * opponents;
  f.reeval_games = 2 * reeval_pairs * opponents;
  f.generation_games = f.step_candidates * f.candidate_games + 2 * f.reeval_games;
  f.minimum = f.generations * f.generation_games;
  return f;
}

std::string TuneBudgetFloor::Explain() const {
  return fmt::format(
      "{} = {} generation{} x ({} candidate{} x {} games + 2 re-evaluations x {} games); "
      "a candidate's evaluation plays {} pair{} x 2 games x {} opponent{}, a "
      "re-evaluation {} pair{} x 2 games x {} opponent{}",
      minimum, generations, generations == 1 ? "" : "s", step_candidates,
      step_candidates == 1 ? "" : "s", candidate_games, reeval_games, pairs,
      pairs == 1 ? "" : "s", opponents, opponents == 1 ? "" : "s", reeval_pairs,
      reeval_pairs == 1 ? "" : "s", opponents, opponents == 1 ? "" : "s");
}

void CheckTuneBudget(std::int64_t budget, const TuneBudgetFloor& f,
                     const std::string& algorithm) {
  if (budget >= f.minimum) return;
  const std::string step =
      f.step_candidates >= 2
          ? fmt::format("one generation of {} ({} candidates at once)", algorithm,
                        f.step_candidates)
          : fmt::format("two generations of {} (one candidate at a time)", algorithm);
  throw std::invalid_argument(fmt::format(
      "budget_games: {} games are fewer than the smallest meaningful budget, {}: "
      "{} with the re-evaluation of its incumbent and leader. {}. Give at least {}, or "
      "lower pairs_per_candidate, reeval_pairs or population",
      budget, f.minimum, step, f.Explain(), f.minimum));
}

nlohmann::ordered_json TuneRunJson(const TuneDef& d, const RunContext& run,
                                   const TuneSpace& ts,
                                   const std::vector<EntrantPtr>& opponents) {
  nlohmann::ordered_json j;
  j["kind"] = "tune";
  j["strategy"] = ts.strategy;
  j["strategy_defaults"] = ts.defaults.resolved;
  nlohmann::ordered_json dims = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < ts.space.size(); ++i) {
    const Dimension& dim = ts.space[i];
    dims.push_back({{"name", dim.name},
                    {"lo", dim.lo},
                    {"hi", dim.hi},
                    {"scale", AxisScaleName(dim.scale)},
                    {"integer", dim.integer},
                    {"start", ts.start[i]}});
  }
  j["tune"] = dims;
  nlohmann::ordered_json fixed = nlohmann::ordered_json::object();
  for (const auto& [name, value] : ts.fixed) {
    fixed[name] = FormatParamValue(*ts.table->Find(name), value);
  }
  j["fixed"] = fixed;
  nlohmann::ordered_json opp = nlohmann::ordered_json::array();
  for (std::size_t e = 0; e < opponents.size(); ++e) {
    opp.push_back({{"spec", opponents[e]->spec},
                   {"resolved", opponents[e]->def->resolved},
                   {"weight", d.opponents[e].weight}});
  }
  j["against"] = opp;
  // Only when on: a run without a hall of fame keeps the header it always had.
  if (d.hall_of_fame > 0) {
    j["hall_of_fame"] = {{"size", d.hall_of_fame}, {"weight", d.hall_of_fame_weight}};
  }
  j["objective"] = d.objective;
  j["algorithm"] = d.algorithm;
  nlohmann::ordered_json ao = nlohmann::ordered_json::object();
  for (const auto& [k, v] : d.algorithm_options) ao[k] = v;  // std::map: sorted
  j["algorithm_options"] = ao;
  j["population"] = d.population;
  j["step"] = d.step;
  j["budget_games"] = d.budget_games;
  j["pairs_per_candidate"] = run.pairs;
  j["reeval_pairs"] = d.reeval_pairs;
  j["racing"] = d.racing;
  j["race_round_pairs"] = d.race_round_pairs;
  j["race_z"] = d.race_z;
  j["seed"] = run.seed;
  j["validation_pairs"] = d.validation_pairs;
  j["sprt"] = {{"elo0", d.sprt_elo0},
               {"elo1", d.sprt_elo1},
               {"alpha", d.sprt_alpha},
               {"beta", d.sprt_beta}};
  j["match"] = nlohmann::ordered_json::parse(MatchConfigJson(run.match));
  return j;
}

namespace {

using Json = nlohmann::ordered_json;

// The header's run.KEY, which must be there.
const Json& Need(const Json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error("the header has no '" + where + key + "'");
  return j.at(key);
}

// A tuned parameter's start as the spec text that gives that value again (shortest
// round-trip digits; a bool's true / false).
std::string StartText(const ParamTable* table, const std::string& name, double v) {
  const ParamSpec* spec = table != nullptr ? table->Find(name) : nullptr;
  if (spec != nullptr && spec->type == ParamType::kBool)
    return v >= 0.5 ? "true" : "false";
  return fmt::format("{}", v);
}

}  // namespace

TuneRunDef TuneRunFromJson(const Json& r, const std::string& base_dir) {
  TuneRunDef out;
  TuneDef& d = out.def;
  RunContext& c = out.run;
  c.base_dir = base_dir;
  c.threads = 1;
  c.progress = false;
  try {
    d.strategy = Need(r, "strategy", "run.").get<std::string>();
    const StrategyInfo* info = FindStrategy(ParseSpec(d.strategy).name);
    const ParamTable* table = info != nullptr ? info->params : nullptr;
    const Json& dims = Need(r, "tune", "run.");
    if (!dims.is_array())
      throw std::runtime_error("the header's 'run.tune' is not a list");
    for (const Json& dim : dims) {
      const std::string name = Need(dim, "name", "run.tune[].").get<std::string>();
      d.tune.push_back({name, Need(dim, "lo", "run.tune[].").get<double>(),
                        Need(dim, "hi", "run.tune[].").get<double>()});
      d.start.emplace_back(
          name, StartText(table, name, Need(dim, "start", "run.tune[].").get<double>()));
    }
    for (const auto& [name, value] : Need(r, "fixed", "run.").items())
      d.fixed.emplace_back(name, value.get<std::string>());
    for (const Json& o : Need(r, "against", "run.")) {
      d.opponents.push_back({Need(o, "spec", "run.against[].").get<std::string>(),
                             Need(o, "weight", "run.against[].").get<double>()});
    }
    if (r.contains("hall_of_fame")) {
      const Json& h = r.at("hall_of_fame");
      d.hall_of_fame = Need(h, "size", "run.hall_of_fame.").get<std::int64_t>();
      d.hall_of_fame_weight = Need(h, "weight", "run.hall_of_fame.").get<double>();
    }
    d.objective = Need(r, "objective", "run.").get<std::string>();
    d.algorithm = Need(r, "algorithm", "run.").get<std::string>();
    for (const auto& [key, value] : Need(r, "algorithm_options", "run.").items())
      d.algorithm_options[key] = value.get<std::string>();
    d.population = Need(r, "population", "run.").get<int>();
    d.step = Need(r, "step", "run.").get<double>();
    d.budget_games = Need(r, "budget_games", "run.").get<std::int64_t>();
    c.pairs = Need(r, "pairs_per_candidate", "run.").get<std::int64_t>();
    d.reeval_pairs = Need(r, "reeval_pairs", "run.").get<std::int64_t>();
    d.racing = Need(r, "racing", "run.").get<bool>();
    d.race_round_pairs = Need(r, "race_round_pairs", "run.").get<std::int64_t>();
    d.race_z = Need(r, "race_z", "run.").get<double>();
    c.seed = Need(r, "seed", "run.").get<std::uint64_t>();
    d.validation_pairs = Need(r, "validation_pairs", "run.").get<std::int64_t>();
    const Json& sprt = Need(r, "sprt", "run.");
    d.sprt_elo0 = Need(sprt, "elo0", "run.sprt.").get<double>();
    d.sprt_elo1 = Need(sprt, "elo1", "run.sprt.").get<double>();
    d.sprt_alpha = Need(sprt, "alpha", "run.sprt.").get<double>();
    d.sprt_beta = Need(sprt, "beta", "run.sprt.").get<double>();
    c.match = MatchConfigFromJson(Need(r, "match", "run."));
    c.minutes = c.match.half_duration / 30.0;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("the header's 'run' is not a tuning run's: " +
                             JsonErrorText(e));
  }
  return out;
}

}  // namespace pitchlab
