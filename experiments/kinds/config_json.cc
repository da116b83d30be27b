// The fully resolved config as JSON (experiment_config.h): the shared keys, then the
// kind's section as its kind resolves it, then every spec it names resolved.
#include "engine/match_config_json.h"
#include "experiments/kinds/experiment_config.h"
#include "strategies/core/registry.h"

namespace pitchlab {

nlohmann::ordered_json ResolvedConfigJson(const ExperimentConfig& c) {
  nlohmann::ordered_json j;
  const std::string kind = c.kind_name();
  j["name"] = c.name;
  j["kind"] = kind;
  j["title"] = c.title;
  j["seed"] = c.seed;
  j["pairs"] = c.pairs;
  j["minutes"] = c.minutes;
  // Only when set: keeping replays changes no game, so a config without it keeps its
  // hash.
  if (!c.keep_replays.SelectsNothing()) j["keep_replays"] = c.keep_replays.text();
  j["match"] = MatchConfigJsonObject(c.match);  // every condition, defaults included
  j[kind] = c.kind->Resolved(*c.section, c);
  // Keyed by the spec as written: the base folder is in no text (base/paths.h).
  nlohmann::ordered_json resolved = nlohmann::ordered_json::object();
  for (const std::string& s : c.kind->Specs(*c.section))
    resolved[s] = ResolveSpec(s, c.base_dir);
  j["resolved"] = resolved;
  return j;
}

}  // namespace pitchlab
