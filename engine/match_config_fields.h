// The match conditions, declared once. Every field of MatchConfig (engine/match_config.h)
// has exactly one entry in one table (MatchFields(), in match_config_fields.cc), as
// strategies declare their parameters (strategies/core/params.h): a dotted key that is
// the field's path in MatchConfig ("camera.position_noise", "field.goal_width",
// "half_duration"), its type, unit, allowed range and a one-line help, and how to read
// and write it. Everything else is derived from the table: ValidateMatchConfig,
// MatchConfigJson and MatchConfigFromJson (engine/match_config_json.h), the `[match]`
// table of experiment configs, the `--match KEY=VALUE` flags, sweeps over match
// conditions and `pitchlab conditions`.
//
// The entries of the stats group that name a definition (stats.possession, stats.passes,
// stats.stalemates; engine/stats_config.h) are choices: one of a list of names, set and
// written by name.
//
// The other entry that is not a number is `field`, the field preset (FieldPresetNames()):
// setting it replaces the whole FieldGeometry by FieldPreset(name), so wherever several
// settings are applied together (ApplyMatchSettings) the preset goes first and explicit
// `field.*` keys override it, whatever their order. In nested layouts (JSON, TOML
// tables) the preset is the field group's `name`, so `field.name` is accepted as its
// key too.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/match_config.h"

namespace pitchlab {

enum class MatchFieldType {
  kNumber,   // a double
  kInteger,  // an int
  kPreset,   // the field preset's name
  kChoice,   // one of `choices` by name (an enum member: its index in `choices`)
};

struct MatchField {
  std::string key;  // dotted path in MatchConfig; "field" for the preset
  MatchFieldType type = MatchFieldType::kNumber;
  std::string unit;             // "m", "s", "Hz", "ticks", ...; "" when dimensionless
  double min = 0.0, max = 0.0;  // the allowed range (numbers)
  bool min_open = false, max_open = false;    // true: that bound is excluded
  std::string help;                           // one line: what it means
  double& (*number)(MatchConfig&) = nullptr;  // kNumber: the member
  int& (*integer)(MatchConfig&) = nullptr;    // kInteger: the member
  // kChoice: the names (index = the enum's value), reading and writing the member by
  // index, and the member's address (for the table's own test).
  std::vector<std::string> choices;
  int (*get_choice)(const MatchConfig&) = nullptr;
  void (*set_choice)(MatchConfig&, int) = nullptr;
  const void* (*choice_member)(const MatchConfig&) = nullptr;

  bool IsNumber() const {
    return type == MatchFieldType::kNumber || type == MatchFieldType::kInteger;
  }
  // A value given by name: the preset or a choice.
  bool IsNamed() const { return !IsNumber(); }
  // The allowed names of a named entry (the presets, or `choices`).
  std::vector<std::string> Names() const;
  // The group: "field", "robot", "ball", "referee", "camera", "stats", or "" for a
  // top-level key
  // (the preset's group is "field").
  std::string_view group() const;
  // The key within its group: "goal_width"; "name" for the preset.
  std::string_view name() const;
  bool InRange(double value) const;
  // "[0, 0.1]", "(0, 0.05]"; for the preset "mirosot, vsss", for a choice its names.
  std::string Range() const;
  // "a number in [0, 0.1] (m)", "an integer in [0, 60] (ticks)", "one of mirosot, vsss".
  std::string Allowed() const;
};

// Every match condition: the nested groups field, robot, ball, referee, camera, stats,
// then the top-level keys, each in its struct's declaration order (the order of
// MatchConfigJson and of `pitchlab conditions`).
const std::vector<MatchField>& MatchFields();
std::vector<std::string> MatchFieldKeys();
// The entry of `key` ("field.name" finds the preset), or nullptr.
const MatchField* FindMatchField(std::string_view key);
// The entry of `key`; throws std::invalid_argument for an unknown key: "unknown match
// condition 'KEY'; " + UnknownMatchFieldHint(key).
const MatchField& MatchFieldOrThrow(std::string_view key);
// "allowed: ...; did you mean 'x'?" for an unknown key: the keys of the group the key
// names, else the groups ("robot.*") and the top-level keys (the whole list is long;
// `pitchlab conditions` prints it).
std::string UnknownMatchFieldHint(std::string_view key);

// A typed value: a number (kNumber, kInteger) or a name (kPreset, kChoice).
using MatchFieldValue = std::variant<double, std::string>;

MatchFieldValue GetMatchField(const MatchConfig& config, const MatchField& field);
// Checks `value` against the entry (type, an integer's integrality, the range, the
// preset's name) and sets it: the preset replaces config.field. Throws
// std::invalid_argument "match condition 'KEY' must be ALLOWED, got VALUE".
void SetMatchField(MatchConfig& config, const MatchField& field,
                   const MatchFieldValue& value);
// The value `text` gives for `field`; throws std::invalid_argument as SetMatchField does
// (a number that is not one, an integer written otherwise, out of range).
MatchFieldValue ParseMatchField(const MatchField& field, std::string_view text);
// SetMatchField(config, MatchFieldOrThrow(key), ParseMatchField(..., text)).
void SetMatchField(MatchConfig& config, std::string_view key, std::string_view text);
// The value as text: shortest round-trip decimal, an integer, or the preset's name.
std::string FormatMatchField(const MatchField& field, const MatchFieldValue& value);

struct MatchSetting {
  const MatchField* field = nullptr;
  MatchFieldValue value;
};
// Applies `settings` (each already checked against its entry, or checked here): the
// preset first, then the others in order, so explicit field.* keys override the preset.
void ApplyMatchSettings(MatchConfig& config, const std::vector<MatchSetting>& settings);
// "KEY=VALUE" (e.g. "camera.position_noise=0.002") as a checked setting. Throws
// std::invalid_argument when there is no '=', the key is unknown or the value invalid.
MatchSetting ParseMatchAssignment(std::string_view assignment);

}  // namespace pitchlab
