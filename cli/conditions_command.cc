// `pitchlab conditions [--json]`: every match condition of the table
// (engine/match_config_fields.h) with its unit, default (the mirosot preset), allowed
// range and help: the keys of `--match KEY=VALUE`, of a config's [match] table and of
// sweeps over `match.KEY`.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "engine/match_config_fields.h"

namespace pitchlab {
namespace {

const char* TypeName(MatchFieldType type) {
  switch (type) {
    case MatchFieldType::kNumber:
      return "number";
    case MatchFieldType::kInteger:
      return "integer";
    case MatchFieldType::kPreset:
      return "preset";
    case MatchFieldType::kChoice:
      return "choice";
  }
  return "?";
}

nlohmann::ordered_json ConditionsJson() {
  const MatchConfig defaults;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const MatchField& f : MatchFields()) {
    nlohmann::ordered_json j;
    j["key"] = f.key;
    j["type"] = TypeName(f.type);
    j["unit"] = f.unit;
    const MatchFieldValue v = GetMatchField(defaults, f);
    if (f.IsNamed()) {
      j["default"] = std::get<std::string>(v);
      j["choices"] = f.Names();
    } else {
      j["default"] = f.type == MatchFieldType::kInteger
                         ? nlohmann::ordered_json(static_cast<int>(std::get<double>(v)))
                         : nlohmann::ordered_json(std::get<double>(v));
      j["min"] = f.min;
      j["max"] = f.max;
      j["min_open"] = f.min_open;
      j["max_open"] = f.max_open;
    }
    j["allowed"] = f.Range();
    j["help"] = f.help;
    list.push_back(j);
  }
  return list;
}

int RunConditions(bool json) {
  if (json) {
    std::cout << ConditionsJson().dump(2) << "\n";
    return 0;
  }
  const MatchConfig defaults;
  std::size_t width = 3;
  for (const MatchField& f : MatchFields()) width = std::max(width, f.key.size());
  const std::string row = "{:<" + std::to_string(width) + "}  {:<6} {:>9}  {:<14} {}\n";
  std::cout << fmt::format(fmt::runtime(row), "key", "unit", "default", "allowed",
                           "help");
  for (const MatchField& f : MatchFields()) {
    std::cout << fmt::format(fmt::runtime(row), f.key, f.unit,
                             FormatMatchField(f, GetMatchField(defaults, f)), f.Range(),
                             f.help);
  }
  std::cout
      << "\nSet them with --match KEY=VALUE (match, tournament, test, tune, run), in "
         "a config's [match] table, or sweep one as match.KEY; ( ) excludes a "
         "bound, [ ] includes it. Setting field applies the preset first; explicit "
         "field.* keys override it. The stats.* keys change how statistics are "
         "measured, not the play (engine/stats_config.h, engine/match_stats.h). The "
         "match length is minutes (--minutes, a config's minutes), never "
         "half_duration.\n";
  return 0;
}

}  // namespace

CommandRunner AddConditionsCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "conditions",
      "List every match condition (field geometry, robot, ball, referee, camera, timing, "
      "physics) with unit, default, allowed range and meaning");
  AddJsonFlag(cmd, json.get(), "Print the list as JSON");
  return [json] { return RunConditions(*json); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("conditions", 70, AddConditionsCommand);
}  // namespace

}  // namespace pitchlab
