// The [sweep] section (sweep_kind.cc declares its keys; sweep_section.cc reads the
// swept parameters).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/toml_section.h"
#include "engine/match_config.h"

namespace pitchlab {

// One swept parameter: a numeric parameter of the swept strategy, or, when its name is
// "match.KEY", a numeric match condition (each point then plays under its own match
// config). Grid: the values `min, min + step, ..., <= max` (or `count` evenly spaced
// values from min to max, or an explicit `values` list); Latin hypercube: the range
// [min, max].
struct SweepParam {
  std::string name;
  double min = 0.0, max = 0.0;
  double step = 0.0;           // grid; 0 = use count
  int count = 0;               // grid; 0 = use step
  std::vector<double> values;  // grid; explicit values (then min/max/step unused)
  bool integer = false;        // the parameter is declared as an integer
  // A value to mark on the plots and to test against the best points (e.g. the paper's
  // k1 = 0.75); in a slices design the base strategy's value when not given.
  std::optional<double> mark;
  std::string mark_label;  // the mark's legend text ("" = "name = value")

  bool IsMatchCondition() const { return name.starts_with(kMatchPrefix); }
  // How many grid values it gives, before integer rounding merges some (a double: a
  // tiny step gives more than any integer holds).
  double GridCount() const {
    if (!values.empty()) return static_cast<double>(values.size());
    if (step > 0) return std::floor((max - min) / step + 1e-9) + 1.0;
    return count;
  }
  // The match condition's key ("camera.position_noise" for
  // "match.camera.position_noise").
  std::string MatchKey() const { return name.substr(kMatchPrefix.size()); }
  static constexpr std::string_view kMatchPrefix = "match.";
};

// The most points a sweep may have (grid values multiplied, or Latin hypercube samples).
inline constexpr double kMaxSweepPoints = 10000;

struct SweepSection {
  std::string strategy;  // base spec of the swept strategy (required); may hold args
  // At least one (required): listed in `opponents`, or read from the pool file `pool`
  // (experiments/config/opponent_pool.h; then rebased to the config's folder).
  std::vector<std::string> opponents;
  // One per opponent (> 0; 1 each when not given): their shares of the pooled result
  // (the "vs the pool" row of every point). They change no game.
  std::vector<double> weights;
  std::string pool;  // the pool file as written ("" = opponents listed in the config)
  // "grid" (1-D or 2-D), "lhs", or "slices": each parameter's grid swept alone, the
  // others at the base strategy's values (1-D slices through a point, e.g. a tuned one).
  std::string design = "grid";
  int samples = 10;                // lhs: number of points
  std::vector<SweepParam> params;  // 1 or 2 for a grid, >= 1 for lhs
};

// [[sweep.params]], read after the strategy and the design (each parameter against
// the resolved strategy's table or the match-condition table); `base_dir` is the
// config's folder.
void ReadSweepParams(const TomlSection& s, const std::string& base_dir, SweepSection& w);
// What needs the config's [match] as well: every point's match conditions valid.
void CheckSweepMatch(const TomlSection& s, const SweepSection& w,
                     const MatchConfig& base);
// The resolved config's "params".
nlohmann::ordered_json SweepParamsJson(const std::vector<SweepParam>& params);

}  // namespace pitchlab
