#include "experiments/kinds/sweep/sweep_best.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/config/opponent_pool.h"
#include "experiments/stats/distributions.h"

namespace pitchlab {
namespace {

// The two-sided 95% quantile for `dof` degrees of freedom (normal when unbounded).
double T95(double dof) {
  if (!(dof < 1e7)) return stats::NormalQuantile(0.975);
  return stats::StudentTQuantile(0.975, std::max(dof, 1.0));
}

// Welch-Satterthwaite degrees of freedom of a sum of independent terms with variances
// v_i and degrees of freedom d_i; infinite when the sum is 0.
double Welch(const std::vector<double>& v, const std::vector<double>& d) {
  double sum = 0.0, den = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    sum += v[i];
    if (v[i] > 0) den += v[i] * v[i] / d[i];
  }
  if (!(sum > 0)) return INFINITY;
  if (!std::isfinite(sum)) return 1.0;
  return sum * sum / den;
}

}  // namespace

RowEstimate EstimateOfRow(const nlohmann::ordered_json& row, const std::string& key) {
  RowEstimate e;
  const std::int64_t n = row.value("pairs", std::int64_t{0});
  e.dof = n >= 2 ? static_cast<double>(n - 1) : 1.0;
  if (key == "goal_diff") {
    e.mean = row.at("goal_diff").get<double>();
    const auto& ci = row.at("goal_diff_ci95");
    e.se = INFINITY;
    if (n >= 2 && ci.at(0).is_number() && ci.at(1).is_number()) {
      e.se = 0.5 * (ci.at(1).get<double>() - ci.at(0).get<double>()) /
             stats::StudentTQuantile(0.975, static_cast<double>(n - 1));
    }
    return e;
  }
  if (key == "score") {
    // The pair scores 0, 1/4, 1/2, 3/4, 1 with the pentanomial counts (loss-loss first).
    const auto& counts = row.at("pentanomial");
    double total = 0.0, sum = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
      const double c = counts[k].get<double>(), x = 0.25 * static_cast<double>(k);
      total += c;
      sum += c * x;
      sum2 += c * x * x;
    }
    e.mean = row.at("score").get<double>();
    e.se = INFINITY;
    if (total >= 2) {
      const double mean = sum / total;
      const double var = std::max(0.0, (sum2 - total * mean * mean) / (total - 1));
      e.se = std::sqrt(var / total);
    }
    return e;
  }
  throw std::invalid_argument("sweep pooling: no standard error for '" + key +
                              "' (goal_diff or score)");
}

PooledValue PoolRows(const std::vector<nlohmann::ordered_json>& rows,
                     const std::vector<double>& weights, const std::string& key) {
  if (rows.empty() || rows.size() != weights.size()) {
    throw std::invalid_argument("sweep pooling: " + std::to_string(rows.size()) +
                                " rows for " + std::to_string(weights.size()) +
                                " weights");
  }
  const std::vector<double> w = NormalisedWeights(weights);
  PooledValue out;
  std::vector<double> vars, dofs;
  for (std::size_t e = 0; e < rows.size(); ++e) {
    const RowEstimate r = EstimateOfRow(rows[e], key);
    out.value += w[e] * r.mean;
    vars.push_back(w[e] * w[e] * r.se * r.se);
    dofs.push_back(r.dof);
  }
  double var = 0.0;
  for (double v : vars) var += v;
  out.se = std::sqrt(var);
  out.dof = Welch(vars, dofs);
  const double half = T95(out.dof) * out.se;
  out.lo = out.value - half;
  out.hi = out.value + half;
  return out;
}

BestOfGroup BestInGroup(const std::string& param, const std::vector<int>& group,
                        const std::vector<double>& x,
                        const std::vector<PooledValue>& pooled,
                        std::optional<double> mark) {
  if (group.empty()) throw std::invalid_argument("sweep best: an empty group");
  BestOfGroup b;
  b.param = param;
  b.points = group;
  std::stable_sort(b.points.begin(), b.points.end(),
                   [&](int p, int q) { return x[p] < x[q]; });
  b.best = b.points.front();
  for (int p : b.points) {
    const double v = pooled[p].value, vb = pooled[b.best].value;
    if (v > vb || (v == vb && p < b.best)) b.best = p;
  }
  b.best_value = x[b.best];
  b.best_result = pooled[b.best];
  b.lo = INFINITY;
  b.hi = -INFINITY;
  std::vector<double> resolutions;
  std::vector<bool> in(x.size(), false);
  const PooledValue& pb = pooled[b.best];
  for (int p : b.points) {
    const PooledValue& pp = pooled[p];
    const double gap = pb.value - pp.value;
    const double vb = pb.se * pb.se, vp = pp.se * pp.se;
    const double crit = T95(Welch({vb, vp}, {pb.dof, pp.dof})) * std::sqrt(vb + vp);
    if (p == b.best || !(gap > crit)) {  // a tie, or an unbounded se, stays in
      in[p] = true;
      b.within_noise.push_back(p);
      b.lo = std::min(b.lo, x[p]);
      b.hi = std::max(b.hi, x[p]);
    }
    resolutions.push_back(T95(pp.dof) * std::sqrt(2.0) * pp.se);
  }
  for (int p : b.points) {
    if (x[p] >= b.lo && x[p] <= b.hi && !in[p]) b.contiguous = false;
  }
  std::sort(resolutions.begin(), resolutions.end());
  const std::size_t n = resolutions.size();
  b.resolution = n % 2 == 1 ? resolutions[n / 2]
                            : 0.5 * (resolutions[n / 2 - 1] + resolutions[n / 2]);
  b.on_bound =
      b.points.size() > 1 && (b.best == b.points.front() || b.best == b.points.back());
  b.mark = mark;
  if (mark) {
    // The nearest points at or below and at or above the mark must both be in.
    int below = -1, above = -1;
    for (int p : b.points) {
      if (x[p] <= *mark) below = p;
      if (x[p] >= *mark && above < 0) above = p;
    }
    b.mark_inside = below >= 0 && above >= 0 && in[below] && in[above];
  }
  return b;
}

nlohmann::ordered_json PooledJson(const PooledValue& v) {
  auto num = [](double d) -> nlohmann::ordered_json {
    if (std::isfinite(d)) return d;
    return nullptr;
  };
  return {{"value", v.value},
          {"ci95", {num(v.lo), num(v.hi)}},
          {"se", num(v.se)},
          {"dof", num(v.dof)}};
}

nlohmann::ordered_json BestJson(const BestOfGroup& b) {
  nlohmann::ordered_json j;
  j["param"] = b.param;
  j["best"] = {
      {"value", b.best_value}, {"point", b.best}, {"result", PooledJson(b.best_result)}};
  j["within_noise"] = {
      {"points", b.within_noise}, {"range", {b.lo, b.hi}}, {"contiguous", b.contiguous}};
  j["on_bound"] = b.on_bound;
  j["resolution"] = std::isfinite(b.resolution) ? nlohmann::ordered_json(b.resolution)
                                                : nlohmann::ordered_json(nullptr);
  j["mark"] = b.mark ? nlohmann::ordered_json(*b.mark) : nlohmann::ordered_json(nullptr);
  j["mark_inside"] = b.mark_inside;
  return j;
}

}  // namespace pitchlab
