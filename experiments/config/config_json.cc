// The fully resolved config as JSON (experiment_config.h).
#include <fmt/format.h>

#include "engine/match_config_json.h"
#include "experiments/config/experiment_config.h"
#include "experiments/tune/tune.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

// Keyed by the spec as written: the base folder is in no text (registry.h).
nlohmann::ordered_json Resolved(const std::vector<std::string>& specs,
                                const std::string& base_dir) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const std::string& s : specs) out[s] = ResolveSpec(s, base_dir);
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
  j["match"] = MatchConfigJsonObject(c.match);  // every condition, defaults included
  std::vector<std::string> specs;
  switch (c.kind) {
    case ExperimentKind::kSeries:
      j["series"] = {{"home", c.series.home},
                     {"away", c.series.away},
                     {"prefix_pairs", c.series.prefix_pairs},
                     {"compare_paper", c.series.compare_paper}};
      // Only when set, so a config without it keeps its hash.
      if (!c.series.fidelity_notes.empty()) {
        j["series"]["fidelity_notes"] = c.series.fidelity_notes;
      }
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
        if (p.mark) q["mark"] = *p.mark;
        if (!p.mark_label.empty()) q["mark_label"] = p.mark_label;
        params.push_back(q);
      }
      j["sweep"] = {{"strategy", c.sweep.strategy},
                    {"opponents", c.sweep.opponents},
                    {"weights", c.sweep.weights},
                    {"pool", c.sweep.pool},
                    {"design", c.sweep.design},
                    {"samples", c.sweep.design == "lhs" ? c.sweep.samples : 0},
                    {"params", params}};
      specs = c.sweep.opponents;
      specs.insert(specs.begin(), c.sweep.strategy);
      break;
    }
    case ExperimentKind::kTune:
      j["tune"] = TuneRunJson(c.tune);  // the stream's header: bounds, start, resolved
      for (const TuneOpponent& o : c.tune.opponents) specs.push_back(o.spec);
      specs.push_back(c.tune.strategy);
      break;
    case ExperimentKind::kSprt:
      j["sprt"] = {{"candidate", c.sprt.candidate}, {"baseline", c.sprt.baseline},
                   {"elo0", c.sprt.elo0},           {"elo1", c.sprt.elo1},
                   {"alpha", c.sprt.alpha},         {"beta", c.sprt.beta}};
      specs = {c.sprt.candidate, c.sprt.baseline};
      break;
  }
  j["resolved"] = Resolved(specs, c.base_dir);
  return j;
}

}  // namespace pitchlab
