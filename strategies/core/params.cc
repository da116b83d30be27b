#include "strategies/core/params.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "base/number_format.h"
#include "base/parse_number.h"
#include "base/suggest.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

std::string Prefix(std::string_view owner, std::string_view name) {
  return "strategy " + Quote(owner) + ": parameter " + Quote(name);
}

// Describes a typed value for "got ..." in messages.
std::string DescribeValue(const ParamValue& v) {
  struct Visitor {
    std::string operator()(double d) const { return "the number " + FormatDouble(d); }
    std::string operator()(std::int64_t i) const {
      return "the integer " + std::to_string(i);
    }
    std::string operator()(bool b) const {
      return std::string("the boolean ") + (b ? "true" : "false");
    }
    std::string operator()(const std::string& s) const {
      return "the string " + Quote(s);
    }
  };
  return std::visit(Visitor{}, v);
}

bool InRange(const ParamSpec& spec, double x) { return x >= spec.min && x <= spec.max; }

void CheckDeclaration(const ParamSpec& s) {
  auto fail = [&](const std::string& what) {
    throw std::logic_error("parameter declaration " + Quote(s.name) + ": " + what);
  };
  if (!IsIdentifier(s.name)) fail("the name must be [A-Za-z_][A-Za-z0-9_]*");
  if (s.name == kParamsFileKey) fail("'params' is reserved for parameter files");
  if (s.help.empty()) fail("needs a one-line help text");
  switch (s.type) {
    case ParamType::kDouble:
      if (!std::holds_alternative<double>(s.default_value))
        fail("default is not a double");
      break;
    case ParamType::kInt:
      if (!std::holds_alternative<std::int64_t>(s.default_value)) {
        fail("default is not an integer");
      }
      break;
    case ParamType::kBool:
      if (!std::holds_alternative<bool>(s.default_value)) fail("default is not a bool");
      break;
    case ParamType::kString:
    case ParamType::kStrategy:
      if (!std::holds_alternative<std::string>(s.default_value)) {
        fail("default is not a string");
      }
      break;
  }
  if (s.IsNumber()) {
    if (!(std::isfinite(s.min) && std::isfinite(s.max) && s.min <= s.max)) {
      fail("needs finite bounds with min <= max");
    }
    const double d = std::holds_alternative<double>(s.default_value)
                         ? std::get<double>(s.default_value)
                         : static_cast<double>(std::get<std::int64_t>(s.default_value));
    if (!InRange(s, d)) fail("default " + FormatDouble(d) + " is outside its range");
    if (s.scale == Scale::kLog && s.min <= 0.0) fail("a log scale needs min > 0");
  } else if (s.scale == Scale::kLog) {
    fail("only numbers have a scale");
  }
}

}  // namespace

// ---------------------------------------------------------------- ParamTable

ParamTable& ParamTable::Double(std::string name, double default_value, double min,
                               double max, std::string unit, std::string help) {
  return Add({std::move(name), ParamType::kDouble, default_value, min, max,
              std::move(unit), std::move(help), /*tunable=*/true, Scale::kLinear});
}

ParamTable& ParamTable::Int(std::string name, std::int64_t default_value,
                            std::int64_t min, std::int64_t max, std::string unit,
                            std::string help) {
  return Add({std::move(name), ParamType::kInt, default_value, static_cast<double>(min),
              static_cast<double>(max), std::move(unit), std::move(help),
              /*tunable=*/true, Scale::kLinear});
}

ParamTable& ParamTable::Bool(std::string name, bool default_value, std::string help) {
  return Add({std::move(name), ParamType::kBool, default_value, 0.0, 1.0, "",
              std::move(help), /*tunable=*/false, Scale::kLinear});
}

ParamTable& ParamTable::String(std::string name, std::string default_value,
                               std::string help) {
  return Add({std::move(name), ParamType::kString, std::move(default_value), 0.0, 0.0, "",
              std::move(help), /*tunable=*/false, Scale::kLinear});
}

ParamTable& ParamTable::NestedStrategy(std::string name, std::string default_spec,
                                       std::string help) {
  return Add({std::move(name), ParamType::kStrategy, std::move(default_spec), 0.0, 0.0,
              "", std::move(help), /*tunable=*/false, Scale::kLinear});
}

ParamSpec& ParamTable::Last(const char* modifier) {
  if (specs_.empty()) {
    throw std::logic_error(std::string("ParamTable::") + modifier +
                           "() needs a parameter declared before it");
  }
  return specs_.back();
}

ParamTable& ParamTable::Log() {
  ParamSpec& s = Last("Log");
  s.scale = Scale::kLog;
  CheckDeclaration(s);
  return *this;
}

ParamTable& ParamTable::Fixed() {
  Last("Fixed").tunable = false;
  return *this;
}

ParamTable& ParamTable::FilePath() {
  ParamSpec& s = Last("FilePath");
  if (s.type != ParamType::kString) {
    throw std::logic_error("parameter " + Quote(s.name) +
                           ": only a string can name a file");
  }
  s.file_path = true;
  return *this;
}

ParamTable& ParamTable::Tunable() {
  ParamSpec& s = Last("Tunable");
  if (!s.IsNumber() && s.type != ParamType::kBool) {
    throw std::logic_error("parameter " + Quote(s.name) +
                           ": only numbers and bools can be tunable");
  }
  s.tunable = true;
  return *this;
}

ParamTable& ParamTable::Add(ParamSpec spec) {
  CheckDeclaration(spec);
  if (Find(spec.name) != nullptr) {
    throw std::logic_error("parameter " + Quote(spec.name) + " declared twice");
  }
  specs_.push_back(std::move(spec));
  return *this;
}

ParamTable& ParamTable::Include(const ParamTable& other) {
  for (const ParamSpec& s : other) Add(s);
  return *this;
}

const ParamSpec* ParamTable::Find(std::string_view name) const {
  for (const ParamSpec& s : specs_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> ParamTable::Names() const {
  std::vector<std::string> names;
  names.reserve(specs_.size());
  for (const ParamSpec& s : specs_) names.push_back(s.name);
  return names;
}

ParamValues ParamTable::Defaults(std::string owner) const {
  ParamValues values(std::move(owner));
  for (const ParamSpec& s : specs_) values.Set(s.name, s.default_value);
  return values;
}

// ---------------------------------------------------------------- ParamValues

void ParamValues::Set(const std::string& name, ParamValue value) {
  for (auto& [key, v] : entries_) {
    if (key == name) {
      v = std::move(value);
      return;
    }
  }
  entries_.emplace_back(name, std::move(value));
}

const ParamValue* ParamValues::Find(std::string_view name) const {
  for (const auto& [key, v] : entries_) {
    if (key == name) return &v;
  }
  return nullptr;
}

const ParamValue& ParamValues::Get(std::string_view name) const {
  if (const ParamValue* v = Find(name)) return *v;
  std::vector<std::string> names;
  for (const auto& [key, v] : entries_) names.push_back(key);
  throw std::invalid_argument("strategy " + Quote(owner_) + " has no parameter " +
                              Quote(name) + "; declared: " + JoinNames(names) +
                              SuggestionSuffix(name, names));
}

double ParamValues::GetDouble(std::string_view name) const {
  const ParamValue& v = Get(name);
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v))
    return static_cast<double>(*i);
  throw std::invalid_argument(Prefix(owner_, name) + " is not a number (it holds " +
                              DescribeValue(v) + ")");
}

std::int64_t ParamValues::GetInt(std::string_view name) const {
  const ParamValue& v = Get(name);
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return *i;
  throw std::invalid_argument(Prefix(owner_, name) + " is not an integer (it holds " +
                              DescribeValue(v) + ")");
}

bool ParamValues::GetBool(std::string_view name) const {
  const ParamValue& v = Get(name);
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  throw std::invalid_argument(Prefix(owner_, name) + " is not a bool (it holds " +
                              DescribeValue(v) + ")");
}

const std::string& ParamValues::GetString(std::string_view name) const {
  const ParamValue& v = Get(name);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw std::invalid_argument(Prefix(owner_, name) + " is not a string (it holds " +
                              DescribeValue(v) + ")");
}

// ---------------------------------------------------------------- formatting

const char* ParamTypeName(ParamType type) {
  switch (type) {
    case ParamType::kDouble:
      return "double";
    case ParamType::kInt:
      return "int";
    case ParamType::kBool:
      return "bool";
    case ParamType::kString:
      return "string";
    case ParamType::kStrategy:
      return "strategy";
  }
  return "?";
}

const char* ScaleName(Scale scale) { return scale == Scale::kLog ? "log" : "linear"; }

std::string FormatParamValue(const ParamSpec& spec, const ParamValue& value) {
  struct Visitor {
    const ParamSpec& spec;
    std::string operator()(double d) const { return FormatDouble(d); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const {
      // A nested spec is already spec text; a plain string may need quotes.
      return spec.type == ParamType::kStrategy ? s : FormatSpecScalar(s);
    }
  };
  return std::visit(Visitor{spec}, value);
}

std::string DescribeAllowed(const ParamSpec& spec) {
  const std::string unit = spec.unit.empty() ? "" : " (" + spec.unit + ")";
  switch (spec.type) {
    case ParamType::kDouble:
      return "a number in [" + FormatDouble(spec.min) + ", " + FormatDouble(spec.max) +
             "]" + unit;
    case ParamType::kInt:
      return "an integer in [" + FormatDouble(spec.min) + ", " + FormatDouble(spec.max) +
             "]" + unit;
    case ParamType::kBool:
      return "true or false";
    case ParamType::kString:
      return "a string";
    case ParamType::kStrategy:
      return "a strategy spec";
  }
  return "?";
}

// ---------------------------------------------------------------- validation

ParamValue CheckParamValue(std::string_view owner, const ParamSpec& spec,
                           ParamValue value) {
  auto fail = [&](const std::string& got) -> ParamValue {
    throw std::invalid_argument(Prefix(owner, spec.name) + " must be " +
                                DescribeAllowed(spec) + ", got " + got);
  };
  switch (spec.type) {
    case ParamType::kDouble: {
      double d;
      if (const double* p = std::get_if<double>(&value)) {
        d = *p;
      } else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) {
        d = static_cast<double>(*i);
      } else {
        return fail(DescribeValue(value));
      }
      if (!std::isfinite(d) || !InRange(spec, d)) return fail(FormatDouble(d));
      return d;
    }
    case ParamType::kInt: {
      const std::int64_t* i = std::get_if<std::int64_t>(&value);
      if (i == nullptr) return fail(DescribeValue(value));
      if (!InRange(spec, static_cast<double>(*i))) return fail(std::to_string(*i));
      return *i;
    }
    case ParamType::kBool:
      if (!std::holds_alternative<bool>(value)) return fail(DescribeValue(value));
      return value;
    case ParamType::kString:
    case ParamType::kStrategy:
      if (!std::holds_alternative<std::string>(value)) return fail(DescribeValue(value));
      return value;
  }
  return value;
}

ParamValue ParseParamValue(std::string_view owner, const ParamSpec& spec,
                           std::string_view text) {
  auto fail = [&]() -> ParamValue {
    throw std::invalid_argument(Prefix(owner, spec.name) + " must be " +
                                DescribeAllowed(spec) + ", got " + Quote(text));
  };
  switch (spec.type) {
    case ParamType::kDouble: {
      const std::optional<double> d = ParseDouble(text);
      if (!d) return fail();
      return CheckParamValue(owner, spec, *d);
    }
    case ParamType::kInt: {
      const std::optional<std::int64_t> i = ParseInt64(text);
      if (!i) return fail();
      return CheckParamValue(owner, spec, *i);
    }
    case ParamType::kBool:
      if (text == "true") return true;
      if (text == "false") return false;
      return fail();
    case ParamType::kString:
    case ParamType::kStrategy:
      return std::string(text);
  }
  return fail();
}

std::string UnknownParamMessage(std::string_view owner, const ParamTable& table,
                                std::string_view name) {
  std::vector<std::string> allowed = table.Names();
  allowed.insert(allowed.begin(), std::string(kParamsFileKey));
  return "strategy " + Quote(owner) + " has no parameter " + Quote(name) +
         "; allowed: " + JoinNames(allowed) + SuggestionSuffix(name, allowed);
}

}  // namespace pitchlab
