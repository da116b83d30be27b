// Declared parameters. Every strategy declares its parameters once, in one ParamTable
// next to the code that reads them, one line per parameter:
//
//   const ParamTable& ChaserParams() {
//     static const ParamTable table =
//         ParamTable()
//             .Double("keeper_line", 0.05, 0.0, 0.2, "m", "goalkeeper's line, from the
//             goal line") .Int("patience", 30, 1, 600, "ticks", "how long to
//             wait").Fixed() .Include(SkillParamTable());
//     return table;
//   }
//
// Numbers are tunable by default (the optimizer builds its search space from the
// tunable ones: bounds, scale, integer or not); `.Fixed()` excludes one, `.Log()` puts
// one on a log scale. The user's values are checked against the table (type, range,
// unknown names with a "did you mean") and collected in ParamValues, which is what a
// strategy's constructor reads.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace pitchlab {

enum class ParamType {
  kDouble,
  kInt,
  kBool,
  kString,
  kStrategy,  // a nested strategy spec (stored as its canonical spec text)
};
enum class Scale { kLinear, kLog };

// A value: double (kDouble), std::int64_t (kInt), bool (kBool), std::string (kString
// and kStrategy).
using ParamValue = std::variant<double, std::int64_t, bool, std::string>;

// The reserved parameter every strategy accepts: `params=FILE.toml` (strategies/
// params_file.h). No table may declare it.
inline constexpr std::string_view kParamsFileKey = "params";

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value = 0.0;
  double min = 0.0;  // inclusive bounds, numbers only
  double max = 0.0;
  std::string unit;  // "m", "m/s", "rad", "s", "ticks", ...; "" when dimensionless
  std::string help;  // one line: what the parameter means
  bool tunable = false;
  Scale scale = Scale::kLinear;  // how an optimizer should search [min, max]
  // A string naming an input file (e.g. `lib`): a relative value is read from the
  // folder of the config that names the spec, not the current directory (registry.h,
  // StrategyDef::base_dir). Its value stays as written; only the team gets the path.
  bool file_path = false;

  bool IsNumber() const { return type == ParamType::kDouble || type == ParamType::kInt; }
};

class ParamValues;

// An ordered table of parameter declarations (declaration order is kept: it is the
// order of `pitchlab strategies`, of resolved specs and of search spaces). Declaration
// mistakes (a bad name, a duplicate, a default outside its range, a log scale with
// min <= 0) are programming errors and throw std::logic_error at once.
class ParamTable {
 public:
  ParamTable& Double(std::string name, double default_value, double min, double max,
                     std::string unit, std::string help);
  ParamTable& Int(std::string name, std::int64_t default_value, std::int64_t min,
                  std::int64_t max, std::string unit, std::string help);
  ParamTable& Bool(std::string name, bool default_value, std::string help);
  ParamTable& String(std::string name, std::string default_value, std::string help);
  // A nested strategy (for strategies that wrap another), default given as a spec.
  ParamTable& NestedStrategy(std::string name, std::string default_spec,
                             std::string help);

  // Modifiers of the parameter declared last.
  ParamTable& Log();       // log scale (needs min > 0)
  ParamTable& Fixed();     // not tunable
  ParamTable& Tunable();   // tunable (numbers are by default; bools may opt in)
  ParamTable& FilePath();  // a string that names an input file (ParamSpec::file_path)

  ParamTable& Add(ParamSpec spec);
  // Appends every parameter of `other` (e.g. SkillParamTable()).
  ParamTable& Include(const ParamTable& other);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  std::vector<ParamSpec>::const_iterator begin() const { return specs_.begin(); }
  std::vector<ParamSpec>::const_iterator end() const { return specs_.end(); }
  std::size_t size() const { return specs_.size(); }
  bool empty() const { return specs_.empty(); }

  const ParamSpec* Find(std::string_view name) const;  // nullptr when undeclared
  std::vector<std::string> Names() const;
  // Every parameter at its default, for the strategy `owner`.
  ParamValues Defaults(std::string owner) const;

 private:
  ParamSpec& Last(const char* modifier);
  std::vector<ParamSpec> specs_;
};

// Resolved values, name -> value in declaration order. Read them once, in the
// strategy's constructor (lookups are linear). Getters throw std::invalid_argument
// naming the strategy when the parameter is undeclared or of another type (GetDouble
// also reads an integer).
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(std::string owner) : owner_(std::move(owner)) {}

  const std::string& owner() const { return owner_; }  // the strategy's name
  const std::vector<std::pair<std::string, ParamValue>>& entries() const {
    return entries_;
  }
  std::size_t size() const { return entries_.size(); }

  // Replaces the value of `name`, or appends it.
  void Set(const std::string& name, ParamValue value);
  const ParamValue* Find(std::string_view name) const;  // nullptr when absent
  bool Has(std::string_view name) const { return Find(name) != nullptr; }

  const ParamValue& Get(std::string_view name) const;
  double GetDouble(std::string_view name) const;
  std::int64_t GetInt(std::string_view name) const;
  bool GetBool(std::string_view name) const;
  const std::string& GetString(std::string_view name) const;
  // A nested strategy's canonical spec (pass it to MakeStrategy).
  const std::string& GetStrategy(std::string_view name) const { return GetString(name); }

  bool operator==(const ParamValues& other) const = default;

 private:
  std::string owner_;
  std::vector<std::pair<std::string, ParamValue>> entries_;
};

// "double", "int", "bool", "string", "strategy"; "linear", "log".
const char* ParamTypeName(ParamType type);
const char* ScaleName(Scale scale);

// A value as spec text: shortest round-trip decimal for doubles ("0.8", "1e-05"),
// integers, true/false, strings bare or quoted as strategies/core/spec.h prints them, and
// a nested spec as its text.
std::string FormatParamValue(const ParamSpec& spec, const ParamValue& value);

// What `spec` accepts, for messages: "a number in [0.1, 3] (m/s)", "an integer in
// [1, 600] (ticks)", "true or false", "a string", "a strategy spec".
std::string DescribeAllowed(const ParamSpec& spec);

// Types spec text against the declaration and checks its range. Throws
// std::invalid_argument naming the strategy `owner`, the parameter, what is allowed
// and what was given. Numbers must be finite; integers must be written as integers.
// A kStrategy value is returned as text (the registry validates the nested spec).
ParamValue ParseParamValue(std::string_view owner, const ParamSpec& spec,
                           std::string_view text);
// Checks a typed value (e.g. read from TOML) against the declaration: an integer is
// accepted for a double; anything else of the wrong type or out of range throws
// std::invalid_argument as above. Returns the value in the declared type.
ParamValue CheckParamValue(std::string_view owner, const ParamSpec& spec,
                           ParamValue value);

// "strategy 'chaser' has no parameter 'sped'; allowed: params, speed, ...; did you
// mean 'speed'?"
std::string UnknownParamMessage(std::string_view owner, const ParamTable& table,
                                std::string_view name);

}  // namespace pitchlab
