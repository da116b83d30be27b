// The [match] table of experiment configs and the --match flags: both are lists of
// settings of the match-condition table (engine/match_config_fields.h).
#include "experiments/config/match_section.h"

#include <stdexcept>

#include "base/number_format.h"
#include "base/suggest.h"

namespace pitchlab {
namespace {

constexpr const char* kHalfDurationKey = "half_duration";
constexpr const char* kLengthIsMinutes =
    "the match length is set by minutes (the whole match, two equal halves; "
    "half_duration = minutes * 30 s is recorded, never set): write minutes = N at the "
    "config's top level, or give --minutes N";

// The value of the scalar `node` at `key` (in the section `s`) for `f`: its TOML type
// must be the entry's and its value in range.
MatchFieldValue TomlValue(const TomlSection& s, const std::string& key,
                          const toml::node& node, const MatchField& f) {
  if (f.IsNamed()) {
    if (!node.is_string()) {
      throw std::invalid_argument(s.At(key) + "must be " + f.Allowed() + ", got " +
                                  TomlTypeDescription(node));
    }
    return s.Choice(key, "", f.Names());
  }
  double v = 0.0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* d = node.as_floating_point();
             d != nullptr && f.type == MatchFieldType::kNumber) {
    v = d->get();
  } else {
    throw std::invalid_argument(s.At(key) + "must be " + f.Allowed() + ", got " +
                                TomlTypeDescription(node));
  }
  if (!f.InRange(v)) {
    throw std::invalid_argument(s.At(key) + "must be " + f.Allowed() + ", got " +
                                FormatDouble(v));
  }
  return v;
}

// Every setting of the table `t` (at dotted path `path`, e.g. "match" or
// "match.camera"), nested tables flattened, in file order. `prefix` is the match key of
// the table ("" or "camera.").
void CollectSettings(const std::string& file, const toml::table& t,
                     const std::string& path, const std::string& prefix,
                     std::vector<MatchSetting>& out) {
  const TomlSection s(file, t, path);
  for (const auto& [k, node] : KeysInFileOrder(t)) {
    const std::string name(k->str());
    const std::string key = prefix + name;
    if (const toml::table* sub = node->as_table()) {
      CollectSettings(file, *sub, path + "." + name, key + ".", out);
      continue;
    }
    const MatchField* f = FindMatchField(key);
    if (f == nullptr) {
      throw std::invalid_argument(TomlWhere(file, k->source()) + ": unknown key 'match." +
                                  key + "' in [match]; " + UnknownMatchFieldHint(key));
    }
    if (f->key == kHalfDurationKey) {
      throw std::invalid_argument(TomlWhere(file, k->source()) + ": key 'match." + key +
                                  "': " + kLengthIsMinutes);
    }
    out.push_back({f, TomlValue(s, name, *node, *f)});
  }
}

}  // namespace

std::vector<MatchSetting> ParseMatchFlags(const std::vector<std::string>& flags) {
  std::vector<MatchSetting> out;
  for (const std::string& flag : flags) {
    try {
      out.push_back(ParseMatchAssignment(flag));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--match " + flag + ": " + e.what());
    }
    if (out.back().field->key == kHalfDurationKey) {
      throw std::invalid_argument("--match " + flag + ": " + kLengthIsMinutes);
    }
  }
  return out;
}

MatchSection ReadMatchSection(const TomlSection& top,
                              const std::vector<std::string>& flags,
                              double minutes_override) {
  const std::string& file = top.file();
  std::vector<MatchSetting> settings;
  const toml::table* m = top.Table("match");
  if (m != nullptr) CollectSettings(file, *m, "match", "", settings);
  MatchSection out;
  out.minutes = top.Double("minutes", 10.0, 0.01, 120.0);
  if (minutes_override > 0) out.minutes = minutes_override;
  // The command line's settings after the file's: the same key is overridden.
  const std::vector<MatchSetting> from_flags = ParseMatchFlags(flags);
  settings.insert(settings.end(), from_flags.begin(), from_flags.end());
  ApplyMatchSettings(out.match, settings);
  out.match.half_duration = out.minutes * 30.0;
  try {
    ValidateMatchConfig(out.match);
  } catch (const std::invalid_argument& e) {
    const std::string where =
        m != nullptr ? TomlWhere(file, m->source()) : TomlWhere(file, {});
    throw std::invalid_argument(where + ": [match]: " + e.what());
  }
  return out;
}

}  // namespace pitchlab
