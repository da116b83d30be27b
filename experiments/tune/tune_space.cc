#include "experiments/tune/tune_space.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "base/number_format.h"
#include "base/parse_number.h"
#include "base/suggest.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text) {
    if (c == sep) {
      out.push_back(Trim(item));
      item.clear();
    } else {
      item += c;
    }
  }
  out.push_back(Trim(item));
  return out;
}

std::vector<std::string> TunableNames(const ParamTable& table) {
  std::vector<std::string> out;
  for (const ParamSpec& s : table) {
    if (s.tunable && (s.IsNumber() || s.type == ParamType::kBool)) out.push_back(s.name);
  }
  return out;
}

const ParamSpec& FindParam(const TuneDef& def, const ParamTable& table, const char* field,
                           const std::string& name) {
  const ParamSpec* spec = table.Find(name);
  if (spec == nullptr) {
    throw std::invalid_argument(
        fmt::format("{}: {}", field, UnknownParamMessage(def.strategy, table, name)));
  }
  return *spec;
}

Dimension MakeDimension(const TuneDef& def, const ParamTable& table,
                        const TunedParam& p) {
  const ParamSpec& spec = FindParam(def, table, "tune", p.name);
  if (!spec.tunable || !(spec.IsNumber() || spec.type == ParamType::kBool)) {
    throw std::invalid_argument(fmt::format(
        "tune: parameter '{}' of strategy '{}' is not tunable (declared fixed or not a "
        "number); tunable: {}",
        p.name, def.strategy, JoinNames(TunableNames(table))));
  }
  Dimension d;
  d.name = spec.name;
  if (spec.type == ParamType::kBool) {
    d.lo = 0.0;
    d.hi = 1.0;
    d.integer = true;
  } else {
    d.lo = spec.min;
    d.hi = spec.max;
    d.integer = spec.type == ParamType::kInt;
    d.scale = spec.scale == Scale::kLog ? AxisScale::kLog : AxisScale::kLinear;
  }
  if (p.lo.has_value() != p.hi.has_value()) {
    throw std::invalid_argument(fmt::format(
        "tune: parameter '{}': give both bounds (name=lo:hi) or neither", p.name));
  }
  if (p.lo) {
    const double lo = *p.lo, hi = *p.hi;
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || lo < d.lo ||
        hi > d.hi) {
      throw std::invalid_argument(
          fmt::format("tune: parameter '{}': bounds {}:{} must satisfy {} <= lo < hi <= "
                      "{} (the declared "
                      "range)",
                      p.name, FormatDouble(lo), FormatDouble(hi), FormatDouble(d.lo),
                      FormatDouble(d.hi)));
    }
    if (d.integer && (lo != std::floor(lo) || hi != std::floor(hi))) {
      throw std::invalid_argument(fmt::format(
          "tune: parameter '{}' is an integer; its bounds {}:{} must be integers", p.name,
          FormatDouble(lo), FormatDouble(hi)));
    }
    d.lo = lo;
    d.hi = hi;
  }
  return d;
}

double RealOf(const ParamSpec& spec, const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1.0 : 0.0;
  throw std::logic_error("tune: parameter '" + spec.name + "' has no numeric value");
}

}  // namespace

std::vector<std::string> TuneSpace::Names() const {
  std::vector<std::string> out;
  for (const ParamSpec* s : specs) out.push_back(s->name);
  return out;
}

ParamValue TuneSpace::ValueOf(std::size_t i, double real) const {
  const ParamSpec& s = *specs.at(i);
  if (s.type == ParamType::kBool) return real >= 0.5;
  if (s.type == ParamType::kInt) return static_cast<std::int64_t>(std::llround(real));
  return real;
}

std::vector<std::pair<std::string, ParamValue>> TuneSpace::Assignments(
    const std::vector<double>& real) const {
  std::vector<std::pair<std::string, ParamValue>> out = fixed;
  for (std::size_t i = 0; i < specs.size(); ++i)
    out.emplace_back(specs[i]->name, ValueOf(i, real.at(i)));
  return out;
}

StrategyDef TuneSpace::DefFor(const std::vector<double>& real) const {
  return WithValues(defaults, Assignments(real));
}

std::string TuneSpace::SpecFor(const std::vector<double>& real) const {
  return DefFor(real).canonical;
}

ParamValues TuneSpace::ValuesFor(const std::vector<double>& real) const {
  ParamValues values(strategy);
  for (auto& [name, value] : Assignments(real)) values.Set(name, std::move(value));
  return values;
}

namespace {

const StrategyInfo& FindTunedStrategy(const std::string& name) {
  const StrategyInfo* info = FindStrategy(name);
  if (info == nullptr) {
    std::vector<std::string> names;
    for (const StrategyInfo* s : RegisteredStrategies()) names.push_back(s->name);
    throw std::invalid_argument(
        fmt::format("strategy: unknown strategy '{}'; allowed: {}{}", name,
                    JoinNames(names), SuggestionSuffix(name, names)));
  }
  return *info;
}

// The fixed values, typed; returns their names.
std::set<std::string> AddFixed(const TuneDef& def, TuneSpace& ts) {
  std::set<std::string> fixed_names;
  for (const auto& [name, text] : def.fixed) {
    const ParamSpec& spec = FindParam(def, *ts.table, "fix", name);
    if (!fixed_names.insert(name).second) {
      throw std::invalid_argument("fix: parameter '" + name + "' is fixed twice");
    }
    ts.fixed.emplace_back(name, ParseParamValue(ts.strategy, spec, text));
  }
  return fixed_names;
}

// One dimension per tuned parameter (every tunable one not fixed, for `all`).
void AddDimensions(const TuneDef& def, const std::set<std::string>& fixed_names,
                   TuneSpace& ts) {
  const ParamTable& table = *ts.table;
  std::vector<TunedParam> tuned = def.tune;
  if (def.tune_all) {
    if (!tuned.empty()) {
      throw std::invalid_argument("tune: 'all' cannot be combined with parameter names");
    }
    for (const std::string& name : TunableNames(table)) {
      if (!fixed_names.count(name)) tuned.push_back({name, {}, {}});
    }
  }
  if (tuned.empty()) {
    throw std::invalid_argument(fmt::format(
        "tune: no parameter to tune; name some (comma separated) or 'all'; tunable: {}",
        JoinNames(TunableNames(table))));
  }
  for (const TunedParam& p : tuned) {
    if (fixed_names.count(p.name)) {
      throw std::invalid_argument("tune: parameter '" + p.name +
                                  "' is both tuned and fixed (--fix); choose one");
    }
    for (const ParamSpec* s : ts.specs) {
      if (s->name == p.name) {
        throw std::invalid_argument("tune: parameter '" + p.name + "' is named twice");
      }
    }
    ts.space.Add(MakeDimension(def, table, p));
    ts.specs.push_back(table.Find(p.name));
  }
}

// The start: the defaults clamped into the bounds, then the overrides.
void SetStart(const TuneDef& def, TuneSpace& ts) {
  for (std::size_t i = 0; i < ts.specs.size(); ++i) {
    const Dimension& d = ts.space[i];
    ts.start.push_back(
        std::clamp(RealOf(*ts.specs[i], ts.specs[i]->default_value), d.lo, d.hi));
  }
  std::set<std::string> started;
  for (const auto& [name, text] : def.start) {
    const ParamSpec& spec = FindParam(def, *ts.table, "start", name);
    std::size_t i = 0;
    while (i < ts.specs.size() && ts.specs[i]->name != name) ++i;
    if (i == ts.specs.size()) {
      throw std::invalid_argument(fmt::format(
          "start: parameter '{}' is not tuned; a start value is allowed only for tuned "
          "parameters: {}",
          name, JoinNames(ts.Names())));
    }
    if (!started.insert(name).second) {
      throw std::invalid_argument("start: parameter '" + name + "' is given twice");
    }
    const double v = RealOf(spec, ParseParamValue(ts.strategy, spec, text));
    const Dimension& d = ts.space[i];
    if (v < d.lo || v > d.hi) {
      throw std::invalid_argument(
          fmt::format("start: parameter '{}' = {} is outside its search bounds [{}, {}]",
                      name, text, FormatDouble(d.lo), FormatDouble(d.hi)));
    }
    ts.start[i] = v;
  }
}

}  // namespace

// `def.strategy` is a registry name or a spec (a library's strategy needs its lib=, and
// its table is the library's: the resolved definition's, not the registered one).
TuneSpace BuildTuneSpace(const TuneDef& def, const std::string& base_dir) {
  FindTunedStrategy(ParseSpec(def.strategy).name);
  TuneSpace ts;
  ts.defaults = ResolveStrategy(def.strategy, base_dir);
  ts.strategy = ts.defaults.info->name;
  ts.table = ts.defaults.info->params;
  AddDimensions(def, AddFixed(def, ts), ts);
  SetStart(def, ts);
  return ts;
}

std::vector<TunedParam> ParseTuneList(const std::string& text, bool* all) {
  *all = false;
  std::vector<TunedParam> out;
  if (Trim(text) == "all") {
    *all = true;
    return out;
  }
  for (const std::string& item : Split(text, ',')) {
    if (item.empty()) {
      throw std::invalid_argument("--tune: empty parameter name in '" + text +
                                  "'; expected name[=lo:hi],... or 'all'");
    }
    TunedParam p;
    const auto eq = item.find('=');
    p.name = Trim(item.substr(0, eq));
    if (eq != std::string::npos) {
      const std::vector<std::string> b = Split(item.substr(eq + 1), ':');
      const std::optional<double> lo = b.size() == 2 ? ParseDouble(b[0]) : std::nullopt;
      const std::optional<double> hi = b.size() == 2 ? ParseDouble(b[1]) : std::nullopt;
      if (!lo || !hi) {
        throw std::invalid_argument(
            "--tune: '" + item +
            "': bounds must be two numbers, name=lo:hi (e.g. k1=0.2:0.9)");
      }
      p.lo = *lo;
      p.hi = *hi;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> ParseAssignments(const std::string& text,
                                                                  const char* option) {
  std::vector<std::pair<std::string, std::string>> out;
  if (Trim(text).empty()) return out;
  for (const std::string& item : Split(text, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || Trim(item.substr(0, eq)).empty() ||
        Trim(item.substr(eq + 1)).empty()) {
      throw std::invalid_argument(
          fmt::format("{}: '{}' is not name=value; expected name=value[,name=value...]",
                      option, item));
    }
    const std::string name = Trim(item.substr(0, eq));
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].first == name) {  // two values for one name: which one is meant?
        throw std::invalid_argument(fmt::format(
            "{}: '{}' is given twice in '{}' (items {} and {}); give each name once",
            option, name, text, i + 1, out.size() + 1));
      }
    }
    out.emplace_back(name, Trim(item.substr(eq + 1)));
  }
  return out;
}

std::vector<TuneOpponent> ParseOpponents(const std::string& text) {
  std::vector<TuneOpponent> out;
  const std::vector<std::string> items = Split(text, ';');
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string& item = items[i];
    if (item.empty()) {
      // 'a;;b' is a typo, never one opponent fewer in silence.
      throw std::invalid_argument(
          fmt::format("--against: '{}' has an empty item, item {} (opponents are "
                      "separated by ';')",
                      text, i + 1));
    }
    TuneOpponent o{item, 1.0};
    // A pool file (@FILE) is kept whole, its weights are the file's: the command
    // expands it (experiments/config/opponent_pool.h).
    // A ':weight' on it would read as part of the file name: refused (a colon after the
    // path's last '/').
    if (item[0] == '@') {
      const auto slash = item.rfind('/');
      const auto colon = item.rfind(':');
      if (colon != std::string::npos && (slash == std::string::npos || colon > slash)) {
        throw std::invalid_argument("--against: '" + item +
                                    "': a pool file takes no ':weight' (the file's " +
                                    "weights are used); write '" + item.substr(0, colon) +
                                    "' and set the weights in the file");
      }
      out.push_back(o);
      continue;
    }
    // A weight is a ':number' suffix after the spec's closing parenthesis, if any.
    const auto colon = item.rfind(':');
    const auto paren = item.rfind(')');
    if (colon != std::string::npos && (paren == std::string::npos || colon > paren)) {
      const std::string wt = Trim(item.substr(colon + 1));
      const std::optional<double> w = ParseDouble(wt);
      if (!w || !(*w > 0)) {
        throw std::invalid_argument("--against: '" + item + "': the weight '" + wt +
                                    "' must be a positive number (spec[:weight])");
      }
      o.spec = Trim(item.substr(0, colon));
      o.weight = *w;
    }
    out.push_back(o);
  }
  if (out.empty()) {
    throw std::invalid_argument(
        "--against: no opponent; expected spec[:weight][;spec...]");
  }
  return out;
}

}  // namespace pitchlab
