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
// The other entries that are not numbers are the presets: `field`, the field preset
// (FieldPresetNames()), and `physics`, the robots' and ball's (engine/physics_preset.h).
// Setting one replaces the groups it sets (FieldGeometry; RobotParams and BallParams)
// by the preset's, so wherever several settings are applied together
// (ApplyMatchSettings) the presets go first and explicit `field.*`, `robot.*` and
// `ball.*` keys override them, whatever their order. In nested layouts (JSON, TOML
// tables) the field preset is the field group's `name`, so `field.name` is accepted as
// its key too; `physics` is a top-level key.
//
// Entries declared after results were first committed (`omit_at_default`) are left out
// of MatchConfigJson while they and the physics preset are at their defaults, so a
// config that does not use them keeps its hash and a stream its header.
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
  kPreset,   // a preset's name (field, physics)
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
  // kPreset: the names, the member holding the name, and setting it (which replaces the
  // groups the preset sets).
  std::vector<std::string> (*preset_names)() = nullptr;
  std::string& (*preset_member)(MatchConfig&) = nullptr;
  void (*apply_preset)(MatchConfig&, const std::string& name) = nullptr;
  // Declared later than the first committed results: see the header comment.
  bool omit_at_default = false;

  bool IsNumber() const {
    return type == MatchFieldType::kNumber || type == MatchFieldType::kInteger;
  }
  // A value given by name: a preset or a choice.
  bool IsNamed() const { return !IsNumber(); }
  // The allowed names of a named entry (the preset's, or `choices`).
  std::vector<std::string> Names() const;
  // The group: "field", "robot", "ball", "referee", "camera", "stats", or "" for a
  // top-level key (the field preset's group is "field"; `physics` is top-level).
  std::string_view group() const;
  // The key within its group: "goal_width"; "name" for the field preset.
  std::string_view name() const;
  bool InRange(double value) const;
  // "[0, 0.1]", "(0, 0.05]"; for a preset "mirosot, vsss", for a choice its names.
  std::string Range() const;
  // "a number in [0, 0.1] (m)", "an integer in [0, 60] (ticks)", "one of mirosot, vsss".
  std::string Allowed() const;
};

// Every match condition: the nested groups field, robot, ball, referee, camera, stats,
// then the top-level keys, each in its struct's declaration order (the order of
// MatchConfigJson and of `pitchlab conditions`).
const std::vector<MatchField>& MatchFields();
std::vector<std::string> MatchFieldKeys();
// A condition off its default: the presets first (against the default preset), then
// every other entry against what its preset set (the default, or the preset's value
// when that preset is not the default). half_duration is left out (the match length is
// the run's minutes).
struct MatchConditionChange {
  const MatchField* field = nullptr;
  std::string value;     // as text (FormatMatchField)
  std::string baseline;  // what it would be without this setting
  std::string preset;    // "" when the baseline is the default, else the preset's name
};
std::vector<MatchConditionChange> ChangedMatchConditions(const MatchConfig& config);

// The preset entry whose preset sets `field`'s value ("field" for field.*, "physics"
// for robot.* and ball.*), or nullptr.
const MatchField* PresetSetting(const MatchField& field);
// Whether MatchConfigJson leaves `field` out of `config` (see omit_at_default above).
bool OmittedFromJson(const MatchConfig& config, const MatchField& field);
// The entry of `key` ("field.name" finds the field preset), or nullptr.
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
// preset's name) and sets it: a preset replaces the groups it sets. Throws
// std::invalid_argument "match condition 'KEY' must be ALLOWED, got VALUE".
void SetMatchField(MatchConfig& config, const MatchField& field,
                   const MatchFieldValue& value);
// The value `text` gives for `field`; throws std::invalid_argument as SetMatchField does
// (a number that is not one, an integer written otherwise, out of range).
MatchFieldValue ParseMatchField(const MatchField& field, std::string_view text);
// SetMatchField(config, MatchFieldOrThrow(key), ParseMatchField(..., text)).
void SetMatchField(MatchConfig& config, std::string_view key, std::string_view text);
// The value as text: shortest round-trip decimal, an integer, or the name.
std::string FormatMatchField(const MatchField& field, const MatchFieldValue& value);

struct MatchSetting {
  const MatchField* field = nullptr;
  MatchFieldValue value;
};
// Applies `settings` (each already checked against its entry, or checked here): the
// presets first, then the others in order, so explicit keys override the presets.
void ApplyMatchSettings(MatchConfig& config, const std::vector<MatchSetting>& settings);
// "KEY=VALUE" (e.g. "camera.position_noise=0.002") as a checked setting. Throws
// std::invalid_argument when there is no '=', the key is unknown or the value invalid.
MatchSetting ParseMatchAssignment(std::string_view assignment);

}  // namespace pitchlab
