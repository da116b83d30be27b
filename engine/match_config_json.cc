#include "engine/match_config_json.h"

#include <stdexcept>
#include <vector>

#include "engine/match_config_fields.h"

namespace pitchlab {
namespace {

using nlohmann::ordered_json;

ordered_json ValueJson(const MatchConfig& c, const MatchField& f) {
  switch (f.type) {
    case MatchFieldType::kNumber:
      return std::get<double>(GetMatchField(c, f));
    case MatchFieldType::kInteger:
      // An integer stays a JSON integer ("substeps":1, not 1.0).
      return static_cast<int>(std::get<double>(GetMatchField(c, f)));
    case MatchFieldType::kPreset:
    case MatchFieldType::kChoice:
      return std::get<std::string>(GetMatchField(c, f));
  }
  return nullptr;
}

// Entries of `group` ("" = the top-level keys) into `out`, in table order, but those
// left out at their defaults (match_config_fields.h).
void AppendGroup(const MatchConfig& c, std::string_view group, ordered_json& out) {
  for (const MatchField& f : MatchFields()) {
    if (f.group() == group && !OmittedFromJson(c, f))
      out[std::string(f.name())] = ValueJson(c, f);
  }
}

std::string Quote(std::string_view s) {
  std::string out = "'";
  out += s;
  out += '\'';
  return out;
}

// One JSON value as a setting of its entry (type-checked here, range-checked when set).
MatchSetting Setting(const std::string& key, const ordered_json& v) {
  const MatchField* found = FindMatchField(key);
  if (found == nullptr) {
    try {
      MatchFieldOrThrow(key);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("match config JSON: ") + e.what());
    }
  }
  const MatchField& f = *found;
  if (f.IsNamed()) {
    if (!v.is_string()) {
      throw std::invalid_argument("match config JSON: " + Quote(key) +
                                  " must be a string (" + f.Allowed() + "), got " +
                                  v.dump());
    }
    return {&f, v.get<std::string>()};
  }
  const bool ok =
      f.type == MatchFieldType::kInteger ? v.is_number_integer() : v.is_number();
  if (!ok) {
    throw std::invalid_argument("match config JSON: " + Quote(key) + " must be " +
                                f.Allowed() + ", got " + v.dump());
  }
  return {&f, v.get<double>()};
}

}  // namespace

ordered_json MatchConfigJsonObject(const MatchConfig& c) {
  ordered_json j = ordered_json::object();
  for (const MatchField& f : MatchFields()) {
    const std::string group(f.group());
    if (group.empty()) {
      if (!OmittedFromJson(c, f)) j[f.key] = ValueJson(c, f);
    } else if (!j.contains(group)) {
      ordered_json g = ordered_json::object();
      AppendGroup(c, group, g);
      j[group] = std::move(g);
    }
  }
  return j;
}

std::string MatchConfigJson(const MatchConfig& c) {
  return MatchConfigJsonObject(c).dump();
}

ordered_json FieldGeometryJson(const FieldGeometry& field) {
  MatchConfig c;
  c.field = field;
  ordered_json j = ordered_json::object();
  AppendGroup(c, "field", j);
  return j;
}

MatchConfig MatchConfigFromJson(const ordered_json& j) {
  if (!j.is_object()) {
    throw std::invalid_argument("match config JSON: expected an object, got " + j.dump());
  }
  std::vector<MatchSetting> settings;
  for (const auto& [key, value] : j.items()) {
    if (value.is_object()) {  // a group: its keys are "group.key"
      for (const auto& [k, v] : value.items())
        settings.push_back(Setting(key + "." + k, v));
    } else {
      settings.push_back(Setting(key, value));
    }
  }
  MatchConfig c;
  ApplyMatchSettings(c, settings);
  ValidateMatchConfig(c);
  return c;
}

MatchConfig MatchConfigFromJson(std::string_view text) {
  const ordered_json j = ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    throw std::invalid_argument("match config JSON: not valid JSON: " +
                                std::string(text.substr(0, 80)));
  }
  return MatchConfigFromJson(j);
}

}  // namespace pitchlab
