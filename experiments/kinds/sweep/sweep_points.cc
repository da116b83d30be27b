#include "experiments/kinds/sweep/sweep_points.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "base/number_format.h"
#include "base/rng.h"
#include "base/seed_streams.h"
#include "engine/match_config_fields.h"
#include "strategies/core/params.h"

namespace pitchlab {
namespace {

// Round-trips through 12 significant digits, so grid arithmetic does not leak
// 0.15000000000000002 into spec strings and file names.
double Clean(double v) { return std::strtod(fmt::format("{:.12g}", v).c_str(), nullptr); }

double Finish(const SweepParam& p, double v) {
  return p.integer ? std::round(v) : Clean(v);
}

}  // namespace

std::vector<double> GridValues(const SweepParam& p) {
  if (!(p.GridCount() <= kMaxSweepPoints)) {  // a config that was not loaded and checked
    throw std::invalid_argument(
        fmt::format("sweep parameter '{}' gives {:.0f} values; at most {:.0f}", p.name,
                    p.GridCount(), kMaxSweepPoints));
  }
  std::vector<double> out;
  auto push = [&](double v) {
    v = Finish(p, v);
    if (out.empty() || out.back() != v) out.push_back(v);
  };
  if (!p.values.empty()) {
    for (double v : p.values) push(v);
  } else if (p.step > 0) {
    const auto n = static_cast<std::int64_t>(std::floor((p.max - p.min) / p.step + 1e-9));
    for (std::int64_t k = 0; k <= n; ++k) push(p.min + static_cast<double>(k) * p.step);
  } else {
    for (int k = 0; k < p.count; ++k) {
      push(p.count == 1 ? p.min : p.min + (p.max - p.min) * k / (p.count - 1));
    }
  }
  return out;
}

std::vector<std::vector<double>> GridPoints(const std::vector<SweepParam>& params) {
  std::vector<std::vector<double>> points = {{}};
  for (const SweepParam& p : params) {
    std::vector<std::vector<double>> next;
    for (const auto& prefix : points) {
      for (double v : GridValues(p)) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<std::vector<double>> LatinHypercube(const std::vector<SweepParam>& params,
                                                int samples, std::uint64_t seed) {
  if (samples > kMaxSweepPoints) {
    throw std::invalid_argument(fmt::format(
        "a Latin hypercube of {} samples; at most {:.0f}", samples, kMaxSweepPoints));
  }
  const auto n = static_cast<std::size_t>(samples < 0 ? 0 : samples);
  std::vector<std::vector<double>> points(n, std::vector<double>(params.size()));
  Rng rng(SeedFor(seed, kLhsStream));
  for (std::size_t d = 0; d < params.size(); ++d) {
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng.Below(i)]);
    const SweepParam& p = params[d];
    for (std::size_t i = 0; i < n; ++i) {
      const double u =
          (static_cast<double>(perm[i]) + rng.Uniform()) / static_cast<double>(n);
      points[i][d] = Finish(p, p.min + (p.max - p.min) * u);
    }
  }
  return points;
}

StrategyDef PointDef(const StrategyDef& base, const std::vector<SweepParam>& params,
                     const std::vector<double>& values) {
  std::vector<std::pair<std::string, ParamValue>> set;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].IsMatchCondition()) continue;
    set.emplace_back(params[i].name,
                     params[i].integer ? ParamValue(static_cast<std::int64_t>(values[i]))
                                       : ParamValue(values[i]));
  }
  return WithValues(base, set);
}

MatchConfig PointMatch(const MatchConfig& base, const std::vector<SweepParam>& params,
                       const std::vector<double>& values) {
  MatchConfig m = base;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].IsMatchCondition()) {
      SetMatchField(m, MatchFieldOrThrow(params[i].MatchKey()), values[i]);
    }
  }
  ValidateMatchConfig(m);
  return m;
}

std::vector<double> BaseValues(const std::vector<SweepParam>& params,
                               const StrategyDef& base) {
  std::vector<double> out;
  for (const SweepParam& p : params) {
    out.push_back(p.integer ? static_cast<double>(base.values.GetInt(p.name))
                            : base.values.GetDouble(p.name));
  }
  return out;
}

std::vector<std::pair<int, std::vector<double>>> SlicePoints(
    const std::vector<SweepParam>& params, const std::vector<double>& base_values) {
  std::vector<std::pair<int, std::vector<double>>> out;
  for (std::size_t k = 0; k < params.size(); ++k) {
    for (double v : GridValues(params[k])) {
      std::vector<double> values = base_values;
      values[k] = v;
      out.emplace_back(static_cast<int>(k), std::move(values));
    }
  }
  return out;
}

std::vector<SweepPoint> SweepPoints(const SweepSection& sweep, const StrategyDef& base,
                                    const MatchConfig& match, std::uint64_t seed) {
  if (sweep.design == "slices") {
    std::vector<SweepPoint> out;
    for (auto& [k, values] : SlicePoints(sweep.params, BaseValues(sweep.params, base))) {
      const std::vector<SweepParam> one = {sweep.params[k]};
      SweepPoint p{values, MakeEntrant(PointDef(base, one, {values[k]})), nullptr, k};
      out.push_back(std::move(p));
    }
    return out;
  }
  const auto values = sweep.design == "lhs"
                          ? LatinHypercube(sweep.params, sweep.samples, seed)
                          : GridPoints(sweep.params);
  const bool sets_match =
      std::any_of(sweep.params.begin(), sweep.params.end(),
                  [](const SweepParam& p) { return p.IsMatchCondition(); });
  std::vector<SweepPoint> out;
  for (const auto& v : values) {
    SweepPoint p{v, MakeEntrant(PointDef(base, sweep.params, v)), nullptr, -1};
    if (sets_match) {
      p.match = std::make_shared<const MatchConfig>(PointMatch(match, sweep.params, v));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace pitchlab
