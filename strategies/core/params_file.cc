#include "strategies/core/params_file.h"

#include <toml++/toml.h>

#include <stdexcept>

#include "base/number_format.h"
#include "base/text_file.h"
#include "base/toml_section.h"

namespace pitchlab {

std::vector<std::pair<std::string, ParamValue>> LoadParamsFile(const std::string& path,
                                                               std::string_view owner,
                                                               const ParamTable& table) {
  const std::string text = ReadTextFile(path, "params file", kMaxParamsFileBytes);

  const toml::table root = ParseTomlOrThrow(text, path);

  const toml::table* values = &root;
  if (const toml::node* params = root.get(kParamsFileKey)) {
    values = params->as_table();
    if (values == nullptr) {
      throw std::invalid_argument(TomlWhere(path, params->source()) +
                                  ": 'params' must be a table of parameter values");
    }
  }

  std::vector<std::pair<std::string, ParamValue>> out;
  for (const auto& [key, node] : KeysInFileOrder(*values)) {
    const std::string name(key->str());
    const ParamSpec* spec = table.Find(name);
    if (spec == nullptr) {
      throw std::invalid_argument(TomlWhere(path, key->source()) + ": " +
                                  UnknownParamMessage(owner, table, name));
    }
    ParamValue raw;
    if (const auto* d = node->as_floating_point()) {
      raw = d->get();
    } else if (const auto* i = node->as_integer()) {
      raw = static_cast<std::int64_t>(i->get());
    } else if (const auto* b = node->as_boolean()) {
      raw = b->get();
    } else if (const auto* s = node->as_string()) {
      raw = s->get();
    } else {
      throw std::invalid_argument(TomlWhere(path, node->source()) + ": strategy '" +
                                  std::string(owner) + "': parameter '" + name +
                                  "' must be " + DescribeAllowed(*spec) + ", got " +
                                  TomlTypeDescription(*node));
    }
    try {
      out.emplace_back(name, CheckParamValue(owner, *spec, std::move(raw)));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(TomlWhere(path, node->source()) + ": " + e.what());
    }
  }
  return out;
}

std::string FormatParamsToml(const ParamValues& values) {
  std::string out = "# parameters for strategy '" + values.owner() + "'\n[params]\n";
  for (const auto& [name, value] : values.entries()) {
    out += name + " = ";
    if (const double* d = std::get_if<double>(&value)) {
      std::string t = FormatDouble(*d);
      // "1" would read back as an integer; TOML floats need a '.' or an exponent.
      if (t.find_first_of(".eE") == std::string::npos) t += ".0";
      out += t;
    } else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) {
      out += std::to_string(*i);
    } else if (const bool* b = std::get_if<bool>(&value)) {
      out += *b ? "true" : "false";
    } else {
      out += TomlString(std::get<std::string>(value));
    }
    out += "\n";
  }
  return out;
}

}  // namespace pitchlab
