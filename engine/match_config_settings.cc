// Reading and writing match conditions by their table entries (match_config_fields.h).
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "base/number_format.h"
#include "base/parse_number.h"
#include "base/suggest.h"
#include "engine/match_config_fields.h"

namespace pitchlab {
namespace {

[[noreturn]] void Fail(const MatchField& f, const std::string& got) {
  throw std::invalid_argument("match condition " + Quote(f.key) + " must be " +
                              f.Allowed() + ", got " + got);
}

}  // namespace

MatchFieldValue GetMatchField(const MatchConfig& config, const MatchField& f) {
  // The accessors take a mutable config so that one member pointer serves reading and
  // writing; reading through it changes nothing.
  MatchConfig& c = const_cast<MatchConfig&>(config);
  switch (f.type) {
    case MatchFieldType::kNumber:
      return f.number(c);
    case MatchFieldType::kInteger:
      return static_cast<double>(f.integer(c));
    case MatchFieldType::kPreset:
      return f.preset_member(c);
    case MatchFieldType::kChoice:
      return f.choices.at(static_cast<std::size_t>(f.get_choice(config)));
  }
  return 0.0;
}

void SetMatchField(MatchConfig& config, const MatchField& f,
                   const MatchFieldValue& value) {
  if (f.type == MatchFieldType::kPreset) {
    const std::string* name = std::get_if<std::string>(&value);
    if (name == nullptr) Fail(f, "the number " + FormatDouble(std::get<double>(value)));
    const std::vector<std::string> names = f.Names();
    bool known = false;
    for (const std::string& n : names) known = known || n == *name;
    if (!known) Fail(f, Quote(*name) + SuggestionSuffix(*name, names));
    f.apply_preset(config, *name);
    return;
  }
  if (f.type == MatchFieldType::kChoice) {
    const std::string* name = std::get_if<std::string>(&value);
    if (name == nullptr) Fail(f, "the number " + FormatDouble(std::get<double>(value)));
    for (std::size_t i = 0; i < f.choices.size(); ++i) {
      if (f.choices[i] == *name) {
        f.set_choice(config, static_cast<int>(i));
        return;
      }
    }
    Fail(f, Quote(*name) + SuggestionSuffix(*name, f.choices));
  }
  const double* v = std::get_if<double>(&value);
  if (v == nullptr) Fail(f, "the string " + Quote(std::get<std::string>(value)));
  if (f.type == MatchFieldType::kInteger && std::trunc(*v) != *v) {
    Fail(f, FormatDouble(*v));
  }
  if (!f.InRange(*v)) Fail(f, FormatDouble(*v));
  if (f.type == MatchFieldType::kInteger) {
    f.integer(config) = static_cast<int>(*v);
  } else {
    f.number(config) = *v;
  }
}

MatchFieldValue ParseMatchField(const MatchField& f, std::string_view text) {
  if (f.IsNamed()) return std::string(text);
  if (f.type == MatchFieldType::kInteger) {
    const std::optional<std::int64_t> i = ParseInt64(text);
    if (!i) Fail(f, Quote(text) + " (not an integer)");
    return static_cast<double>(*i);
  }
  const std::optional<double> d = ParseDouble(text);
  if (!d) Fail(f, Quote(text) + " (not a number)");
  return *d;
}

void SetMatchField(MatchConfig& config, std::string_view key, std::string_view text) {
  const MatchField& f = MatchFieldOrThrow(key);
  SetMatchField(config, f, ParseMatchField(f, text));
}

std::string FormatMatchField(const MatchField& f, const MatchFieldValue& value) {
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  const double v = std::get<double>(value);
  if (f.type == MatchFieldType::kInteger)
    return std::to_string(static_cast<long long>(v));
  return FormatDouble(v);
}

void ApplyMatchSettings(MatchConfig& config, const std::vector<MatchSetting>& settings) {
  for (const MatchSetting& s : settings) {
    if (s.field->type == MatchFieldType::kPreset)
      SetMatchField(config, *s.field, s.value);
  }
  for (const MatchSetting& s : settings) {
    if (s.field->type != MatchFieldType::kPreset)
      SetMatchField(config, *s.field, s.value);
  }
}

MatchSetting ParseMatchAssignment(std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument("match condition " + Quote(assignment) +
                                ": expected KEY=VALUE, e.g. camera.position_noise=0.002");
  }
  std::string_view key = assignment.substr(0, eq);
  while (!key.empty() && key.back() == ' ') key.remove_suffix(1);
  std::string_view text = assignment.substr(eq + 1);
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  const MatchField& f = MatchFieldOrThrow(key);
  MatchSetting s{&f, ParseMatchField(f, text)};
  MatchConfig probe;  // checks type and range now, so the error names this assignment
  SetMatchField(probe, f, s.value);
  return s;
}

}  // namespace pitchlab
