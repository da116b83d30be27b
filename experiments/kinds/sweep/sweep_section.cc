// The swept parameters of the [sweep] section (sweep_section.h), each a numeric
// parameter of the strategy or a numeric match condition ("match.KEY").
#include "experiments/kinds/sweep/sweep_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "base/number_format.h"
#include "engine/match_config_fields.h"
#include "strategies/core/registry.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

// What one swept parameter may take.
struct Domain {
  bool integer = false;
  double lo = 0.0, hi = 0.0;  // inclusive bounds for reading min and max
  // Throws std::invalid_argument (without a position) for a value it does not take.
  std::function<void(double)> check;
};

Domain StrategyDomain(const TomlSection& s, const ParamTable& table,
                      const std::string& owner, const std::string& name) {
  const ParamSpec* spec = table.Find(name);
  if (spec == nullptr) {
    throw std::invalid_argument(s.At("name") + UnknownParamMessage(owner, table, name));
  }
  if (!spec->IsNumber()) {
    throw std::invalid_argument(s.At("name") + "parameter '" + name + "' of '" + owner +
                                "' is " + DescribeAllowed(*spec) +
                                "; only numbers can be swept");
  }
  Domain d;
  d.integer = spec->type == ParamType::kInt;
  d.lo = spec->min;
  d.hi = spec->max;
  d.check = [owner, spec, integer = d.integer](double v) {
    CheckParamValue(owner, *spec,
                    integer ? ParamValue(static_cast<std::int64_t>(v)) : ParamValue(v));
  };
  return d;
}

Domain MatchDomain(const TomlSection& s, const std::string& key) {
  const MatchField* f = FindMatchField(key);
  if (f == nullptr) {
    throw std::invalid_argument(s.At("name") + "unknown match condition '" + key + "'; " +
                                UnknownMatchFieldHint(key));
  }
  if (!f->IsNumber()) {
    throw std::invalid_argument(s.At("name") + "match condition '" + key + "' is " +
                                f->Allowed() + "; only numbers can be swept");
  }
  Domain d;
  d.integer = f->type == MatchFieldType::kInteger;
  d.lo = f->min;
  d.hi = f->max;
  d.check = [f](double v) {
    MatchConfig probe;
    SetMatchField(probe, *f, v);  // type, integrality and range
  };
  return d;
}

// `check` with the position of `key` in front of its message.
void CheckAt(const TomlSection& s, const std::string& key, const Domain& d, double v) {
  try {
    d.check(v);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.At(key) + e.what());
  }
}

void ReadSweepParam(const TomlSection& s, const ParamTable& table,
                    const std::string& owner, bool lhs, SweepParam& p) {
  s.CheckNoUnknownKeys(
      {"name", "min", "max", "step", "count", "values", "mark", "mark_label"});
  p.name = s.RequiredString(
      "name",
      "a numeric parameter of the swept strategy, or match.KEY for a match "
      "condition");
  const Domain d = p.IsMatchCondition() ? MatchDomain(s, p.MatchKey())
                                        : StrategyDomain(s, table, owner, p.name);
  p.integer = d.integer;
  if (s.Has("mark")) {
    p.mark = s.Double("mark", 0.0, d.lo, d.hi);
    if (d.integer && *p.mark != std::round(*p.mark)) {
      throw std::invalid_argument(s.At("mark") + "parameter '" + p.name +
                                  "' is an integer; the mark must be one, got " +
                                  FormatDouble(*p.mark));
    }
    CheckAt(s, "mark", d, *p.mark);
  }
  p.mark_label = s.String("mark_label", "");
  if (!p.mark_label.empty() && !p.mark) {
    throw std::invalid_argument(s.At("mark_label") + "labels a mark: give mark too");
  }
  p.values = s.Doubles("values");
  for (double v : p.values) CheckAt(s, "values", d, v);
  // A value given twice would be one point played twice in silence.
  for (std::size_t i = 0; i < p.values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (p.values[j] == p.values[i]) {
        throw std::invalid_argument(
            s.At("values") + fmt::format("value {} is given twice (entries {} and {}); "
                                         "give every value once",
                                         FormatDouble(p.values[i]), j + 1, i + 1));
      }
    }
  }
  if (!p.values.empty()) {
    if (lhs)
      throw std::invalid_argument(s.At("values") +
                                  "a Latin hypercube takes min and max, not values");
    if (s.Has("min") || s.Has("max") || s.Has("step") || s.Has("count")) {
      throw std::invalid_argument(
          s.At("values") + "give either values or min/max with step or count, not both");
    }
    p.min = p.values.front();
    p.max = p.values.back();
    return;
  }
  if (!s.Has("min") || !s.Has("max")) {
    throw std::invalid_argument(s.Where("min") + ": key '" + s.Path("min") +
                                "': missing required key (give min and max, or values)");
  }
  p.min = s.Double("min", d.lo, d.lo, d.hi);
  p.max = s.Double("max", d.hi, d.lo, d.hi);
  CheckAt(s, "min", d, p.min);  // an open bound of a match condition
  CheckAt(s, "max", d, p.max);
  if (!(p.min < p.max)) {
    throw std::invalid_argument(s.At("max") + "must be greater than min (" +
                                FormatDouble(p.min) + "), got " + FormatDouble(p.max));
  }
  if (lhs) {
    if (s.Has("step") || s.Has("count")) {
      throw std::invalid_argument(
          s.At(s.Has("step") ? "step" : "count") +
          "a Latin hypercube takes min and max only (the number of points is "
          "sweep.samples)");
    }
    return;
  }
  p.step = s.Double("step", 0.0, 0.0, p.max - p.min);
  p.count =
      static_cast<int>(s.Int("count", 0, 2, static_cast<std::int64_t>(kMaxSweepPoints)));
  if ((p.step > 0) == (p.count > 0)) {
    throw std::invalid_argument(
        s.At("step") +
        "a grid parameter needs exactly one of step (> 0) or count (>= 2)");
  }
  // Counted before any value is made: step = 1e-12 must not build 10^12 of them.
  if (!(p.GridCount() <= kMaxSweepPoints)) {
    throw std::invalid_argument(
        s.At("step") +
        fmt::format("step {} from {} to {} gives {:.0f} values; a sweep has "
                    "at most {:.0f} points (use a larger step)",
                    FormatDouble(p.step), FormatDouble(p.min), FormatDouble(p.max),
                    p.GridCount(), kMaxSweepPoints));
  }
}

// Every point of the sweep lies in the box of the swept match conditions' ranges and
// the cross-field checks of ValidateMatchConfig are linear or monotone in each value,
// so checking the box's corners checks every point (with at most 12 swept conditions;
// beyond, each condition's extremes alone).
void CheckMatchCorners(const TomlSection& s, const std::vector<SweepParam>& params,
                       const MatchConfig& base) {
  std::vector<std::pair<const MatchField*, std::array<double, 2>>> swept;
  for (const SweepParam& p : params) {
    if (!p.IsMatchCondition()) continue;
    std::array<double, 2> ends = {p.min, p.max};
    if (!p.values.empty()) {
      const auto [lo, hi] = std::minmax_element(p.values.begin(), p.values.end());
      ends = {*lo, *hi};
    }
    swept.push_back({FindMatchField(p.MatchKey()), ends});
  }
  const bool corners = swept.size() <= 12;
  const std::size_t n = corners ? std::size_t{1} << swept.size() : 2 * swept.size();
  for (std::size_t k = 0; k < n; ++k) {
    MatchConfig c = base;
    std::string at;
    for (std::size_t i = 0; i < swept.size(); ++i) {
      if (!corners && i != k / 2) continue;
      const double v = swept[i].second[corners ? (k >> i) & 1 : k % 2];
      SetMatchField(c, *swept[i].first, v);
      at += (at.empty() ? "" : ", ") + swept[i].first->key + " = " + FormatDouble(v);
    }
    try {
      ValidateMatchConfig(c);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.At("params") + "the swept match conditions do not " +
                                  "fit the [match] config at " + at + ": " + e.what());
    }
  }
}

}  // namespace

void ReadSweepParams(const TomlSection& s, const std::string& base_dir, SweepSection& w) {
  const bool lhs = w.design == "lhs";
  const bool slices = w.design == "slices";
  const std::vector<const toml::table*> tables = s.Tables("params");
  if (tables.empty()) {
    throw std::invalid_argument(s.Where("params") + ": missing required key '" +
                                s.Path("params") +
                                "' (one [[sweep.params]] table per swept parameter)");
  }
  if (!lhs && !slices && tables.size() > 2) {
    throw std::invalid_argument(
        s.At("params") +
        fmt::format(
            "a grid sweeps 1 or 2 parameters, got {} (use design = \"lhs\" for more)",
            tables.size()));
  }
  const Spec base = ParseSpec(w.strategy);
  // The resolved table: a library's strategy sweeps the parameters its library declares.
  const StrategyDef resolved = ResolveStrategy(w.strategy, base_dir);
  const StrategyInfo* info = resolved.info;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    SweepParam p;
    ReadSweepParam(
        TomlSection(s.file(), *tables[i], fmt::format("{}[{}]", s.Path("params"), i)),
        *info->params, base.name, lhs, p);
    for (const SweepParam& q : w.params) {
      if (q.name == p.name) {
        throw std::invalid_argument(TomlWhere(s.file(), tables[i]->source()) + ": key '" +
                                    s.Path("params") + "': parameter '" + p.name +
                                    "' is swept twice");
      }
    }
    if (slices && p.IsMatchCondition()) {
      throw std::invalid_argument(
          TomlWhere(s.file(), tables[i]->source()) + ": key '" + s.Path("params") +
          "': a slices design sweeps the strategy's parameters (through its values); '" +
          p.name + "' is a match condition (use design = \"grid\")");
    }
    w.params.push_back(std::move(p));
  }
  if (lhs || (!slices && w.params.size() == 2)) {
    for (std::size_t i = 0; i < w.params.size(); ++i) {
      if (w.params[i].mark) {
        throw std::invalid_argument(
            TomlWhere(s.file(), tables[i]->source()) + ": key '" + s.Path("params") +
            "': a mark is drawn on 1-D curves and tested against their best points: it "
            "goes with a 1-parameter grid or a slices design, not " +
            (lhs ? std::string("a Latin hypercube") : std::string("a 2-D grid")));
      }
    }
  }
  if (slices) {
    double points = 0;
    for (const SweepParam& p : w.params) points += p.GridCount();
    if (points > kMaxSweepPoints) {
      throw std::invalid_argument(
          s.At("params") + fmt::format("the slices have {:.0f} points; a sweep has at "
                                       "most {:.0f} (use fewer values)",
                                       points, kMaxSweepPoints));
    }
  } else if (!lhs) {
    double points = 1;
    for (const SweepParam& p : w.params) points *= p.GridCount();
    if (points > kMaxSweepPoints) {
      throw std::invalid_argument(
          s.At("params") + fmt::format("the grid has {:.0f} points; a sweep has at most "
                                       "{:.0f} (use fewer values)",
                                       points, kMaxSweepPoints));
    }
  }
}

void CheckSweepMatch(const TomlSection& s, const SweepSection& w,
                     const MatchConfig& base) {
  CheckMatchCorners(s, w.params, base);
}

nlohmann::ordered_json SweepParamsJson(const std::vector<SweepParam>& ps) {
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (const SweepParam& p : ps) {
    nlohmann::ordered_json q;
    q["name"] = p.name;
    q["min"] = p.min;
    q["max"] = p.max;
    q["step"] = p.step;
    q["count"] = p.count;
    q["values"] = p.values;
    q["integer"] = p.integer;
    if (p.mark) q["mark"] = *p.mark;
    if (!p.mark_label.empty()) q["mark_label"] = p.mark_label;
    params.push_back(q);
  }
  return params;
}

}  // namespace pitchlab
