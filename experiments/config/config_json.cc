// The fully resolved config as JSON (experiment_config.h).
#include <fmt/format.h>

#include "engine/match_config_json.h"
#include "experiments/config/experiment_config.h"
#include "strategies/registry.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json Resolved(const std::vector<std::string>& specs) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const std::string& s : specs) out[s] = ResolveSpec(s);
  return out;
}

nlohmann::ordered_json Pairs(const std::vector<std::pair<std::string, std::string>>& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [k, x] : v) out[k] = x;
  return out;
}

}  // namespace

nlohmann::ordered_json ResolvedConfigJson(const ExperimentConfig& c) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  j["kind"] = ExperimentKindName(c.kind);
  j["title"] = c.title;
  j["seed"] = c.seed;
  j["pairs"] = c.pairs;
  j["minutes"] = c.minutes;
  // Only when set: keeping replays changes no game, so a config without it keeps its hash.
  if (!c.keep_replays.SelectsNothing()) j["keep_replays"] = c.keep_replays.text();
  j["match"] = {{"field", c.field},
                {"camera_noise", c.camera_noise},
                {"heading_noise", c.heading_noise},
                {"latency", c.latency}};
  std::vector<std::string> specs;
  switch (c.kind) {
    case ExperimentKind::kSeries:
      j["series"] = {{"home", c.series.home},
                     {"away", c.series.away},
                     {"prefix_pairs", c.series.prefix_pairs},
                     {"compare_paper", c.series.compare_paper}};
      specs = {c.series.home, c.series.away};
      break;
    case ExperimentKind::kTournament:
      j["tournament"] = {
          {"entrants", c.tournament.entrants},
          {"gauntlet", c.tournament.gauntlet},
          {"candidates", c.tournament.candidates},
          {"anchor", c.tournament.anchor.empty() ? c.tournament.entrants.back()
                                                 : c.tournament.anchor}};
      specs = c.tournament.entrants;
      break;
    case ExperimentKind::kSweep: {
      nlohmann::ordered_json params = nlohmann::ordered_json::array();
      for (const SweepParam& p : c.sweep.params) {
        nlohmann::ordered_json q;
        q["name"] = p.name;
        q["min"] = p.min;
        q["max"] = p.max;
        q["step"] = p.step;
        q["count"] = p.count;
        q["values"] = p.values;
        q["integer"] = p.integer;
        params.push_back(q);
      }
      j["sweep"] = {{"strategy", c.sweep.strategy},
                    {"opponents", c.sweep.opponents},
                    {"design", c.sweep.design},
                    {"samples", c.sweep.design == "lhs" ? c.sweep.samples : 0},
                    {"params", params}};
      specs = c.sweep.opponents;
      specs.insert(specs.begin(), c.sweep.strategy);
      break;
    }
    case ExperimentKind::kTune: {
      const TuneDef& d = c.tune;
      nlohmann::ordered_json t;
      t["strategy"] = d.strategy;
      t["tune_all"] = d.tune_all;
      nlohmann::ordered_json params = nlohmann::ordered_json::array();
      for (const TunedParam& p : d.tune) {
        nlohmann::ordered_json q;
        q["name"] = p.name;
        q["lo"] = p.lo ? nlohmann::ordered_json(*p.lo) : nlohmann::ordered_json();
        q["hi"] = p.hi ? nlohmann::ordered_json(*p.hi) : nlohmann::ordered_json();
        params.push_back(q);
      }
      t["params"] = params;
      t["fixed"] = Pairs(d.fixed);
      t["start"] = Pairs(d.start);
      nlohmann::ordered_json opp = nlohmann::ordered_json::array();
      for (const TuneOpponent& o : d.opponents) {
        opp.push_back({{"spec", o.spec}, {"weight", o.weight}});
        specs.push_back(o.spec);
      }
      t["opponents"] = opp;
      t["objective"] = d.objective;
      t["algorithm"] = d.algorithm;
      nlohmann::ordered_json ao = nlohmann::ordered_json::object();
      for (const auto& [k, v] : d.algorithm_options) ao[k] = v;  // std::map: sorted
      t["algorithm_options"] = ao;
      t["population"] = d.population;
      t["step"] = d.step;
      t["budget_games"] = d.budget_games;
      t["pairs_per_candidate"] = d.pairs_per_candidate;
      t["reeval_pairs"] = d.reeval_pairs;
      t["racing"] = d.racing;
      t["race_round_pairs"] = d.race_round_pairs;
      t["race_z"] = d.race_z;
      t["validation_pairs"] = d.validation_pairs;
      t["sprt"] = {{"elo0", d.sprt_elo0},
                   {"elo1", d.sprt_elo1},
                   {"alpha", d.sprt_alpha},
                   {"beta", d.sprt_beta}};
      j["tune"] = t;
      break;
    }
  }
  j["match_config"] = nlohmann::ordered_json::parse(MatchConfigJson(c.Match()));
  j["resolved"] = Resolved(specs);
  return j;
}

}  // namespace pitchlab
