// `pitchlab strategies [--json] [--lib team.so]`: every registered strategy with its
// parameter table, or the one that plays a team library, with the table it declares.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "base/number_format.h"
#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "strategies/core/registry.h"
#include "strategies/foreign/library_strategy.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json ValueJson(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

nlohmann::ordered_json StrategiesJson(const std::vector<const StrategyInfo*>& infos) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const StrategyInfo* info : infos) {
    nlohmann::ordered_json params = nlohmann::ordered_json::array();
    for (const ParamSpec& p : *info->params) {
      nlohmann::ordered_json j;
      j["name"] = p.name;
      j["type"] = ParamTypeName(p.type);
      j["default"] = ValueJson(p.default_value);
      if (p.IsNumber()) j["range"] = {p.min, p.max};
      j["unit"] = p.unit;
      j["help"] = p.help;
      j["tunable"] = p.tunable;
      if (p.IsNumber()) j["scale"] = ScaleName(p.scale);
      params.push_back(j);
    }
    list.push_back(
        {{"name", info->name}, {"summary", info->summary}, {"params", params}});
  }
  return list;
}

int RunStrategies(bool json, const std::string& lib) {
  std::vector<const StrategyInfo*> infos = RegisteredStrategies();
  StrategyDef library;  // holds the library's table while it is printed
  if (!lib.empty()) {
    library = ResolveStrategy(simurosot::SpecForLibrary(lib));
    infos = {library.info};
  }
  if (json) {
    std::cout << StrategiesJson(infos).dump(2) << "\n";
    return 0;
  }
  for (const StrategyInfo* info : infos) {
    std::cout << fmt::format("{} — {}\n", info->name, info->summary);
    if (info->params->empty()) {
      std::cout << "    (no parameters)\n\n";
      continue;
    }
    std::cout << fmt::format("    {:<28} {:<8} {:>10} {:>22} {:<6} {:<4} {}\n",
                             "parameter", "type", "default", "range", "unit", "tune",
                             "meaning");
    for (const ParamSpec& p : *info->params) {
      const std::string range =
          p.IsNumber() ? fmt::format("[{}, {}]", FormatDouble(p.min), FormatDouble(p.max))
                       : "";
      std::cout << fmt::format("    {:<28} {:<8} {:>10} {:>22} {:<6} {:<4} {}\n", p.name,
                               ParamTypeName(p.type),
                               FormatParamValue(p, p.default_value), range, p.unit,
                               p.tunable ? "yes" : "no", p.help);
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

CommandRunner AddStrategiesCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto lib = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "strategies", "List every registered strategy with its parameter table");
  AddJsonFlag(cmd, json.get(), "Print the list as JSON");
  cmd->add_option("--lib", *lib,
                  "A team library (.so): list only the strategy that plays it, with the "
                  "parameters the library declares");
  return [json, lib] { return RunStrategies(*json, *lib); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("strategies", 60, AddStrategiesCommand);
}  // namespace

}  // namespace pitchlab
