// The [match] table of experiment configs and the --match flags: both are lists of
// settings of the match-condition table (engine/match_config_fields.h).
#include <stdexcept>

#include "base/number_format.h"
#include "base/suggest.h"
#include "experiments/config/config_sections.h"
#include "experiments/config/match_flags.h"

namespace pitchlab {
namespace {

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
                     std::vector<MatchSetting>& out, bool* sets_half_duration) {
  const TomlSection s(file, t, path);
  for (const auto& [k, node] : KeysInFileOrder(t)) {
    const std::string name(k->str());
    const std::string key = prefix + name;
    if (const toml::table* sub = node->as_table()) {
      CollectSettings(file, *sub, path + "." + name, key + ".", out, sets_half_duration);
      continue;
    }
    const MatchField* f = FindMatchField(key);
    if (f == nullptr) {
      throw std::invalid_argument(TomlWhere(file, k->source()) + ": unknown key 'match." +
                                  key + "' in [match]; " + UnknownMatchFieldHint(key));
    }
    out.push_back({f, TomlValue(s, name, *node, *f)});
    if (f->key == "half_duration") *sets_half_duration = true;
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
  }
  return out;
}

bool SetsHalfDuration(const std::vector<MatchSetting>& settings) {
  for (const MatchSetting& s : settings) {
    if (s.field->key == "half_duration") return true;
  }
  return false;
}

MatchConfig MatchWithFlags(MatchConfig base, const std::vector<std::string>& flags,
                           double* minutes, bool minutes_given) {
  const std::vector<MatchSetting> settings = ParseMatchFlags(flags);
  base.half_duration = *minutes * 30.0;
  const bool sets_length = SetsHalfDuration(settings);
  if (sets_length && minutes_given) {
    throw std::invalid_argument(
        "--minutes and --match half_duration=... both set the match length; give one");
  }
  ApplyMatchSettings(base, settings);
  ValidateMatchConfig(base);
  if (sets_length) *minutes = base.half_duration / 30.0;
  return base;
}

void ReadMatch(const TomlSection& top, const ConfigOverrides& o, ExperimentConfig& c) {
  const std::string& file = top.file();
  std::vector<MatchSetting> settings;
  bool file_half_duration = false;
  const toml::table* m = top.Table("match");
  if (m != nullptr) CollectSettings(file, *m, "match", "", settings, &file_half_duration);
  if (file_half_duration && top.Has("minutes")) {
    throw std::invalid_argument(top.At("minutes") +
                                "give either minutes or [match] half_duration, not both");
  }
  c.minutes = top.Double("minutes", 10.0, 0.01, 120.0);
  const std::vector<MatchSetting> flags = ParseMatchFlags(o.match);
  if (SetsHalfDuration(flags) && o.minutes > 0) {
    throw std::invalid_argument(
        "--minutes and --match half_duration=... both set the match length; give one");
  }
  const bool sets_length = file_half_duration || SetsHalfDuration(flags);
  // The command line's settings after the file's: the same key is overridden.
  settings.insert(settings.end(), flags.begin(), flags.end());
  if (o.minutes > 0) c.minutes = o.minutes;
  c.match = MatchConfig{};
  c.match.half_duration = c.minutes * 30.0;
  ApplyMatchSettings(c.match, settings);
  if (o.minutes > 0) {
    c.match.half_duration = o.minutes * 30.0;  // the quick-look knob wins
  } else if (sets_length) {
    c.minutes = c.match.half_duration / 30.0;
  }
  try {
    ValidateMatchConfig(c.match);
  } catch (const std::invalid_argument& e) {
    const std::string where =
        m != nullptr ? TomlWhere(file, m->source()) : TomlWhere(file, {});
    throw std::invalid_argument(where + ": [match]: " + e.what());
  }
}

}  // namespace pitchlab
