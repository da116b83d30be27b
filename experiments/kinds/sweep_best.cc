#include "experiments/kinds/sweep_best.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "experiments/stats/distributions.h"

namespace pitchlab {
namespace {

constexpr double kZ95 = 1.959963984540054;  // NormalQuantile(0.975)

double JsonNumberOr(const nlohmann::ordered_json& v, double fallback) {
  return v.is_number() ? v.get<double>() : fallback;
}

}  // namespace

PooledValue PoolRows(const std::vector<nlohmann::ordered_json>& rows,
                     const std::vector<double>& weights, const std::string& key) {
  if (rows.empty() || rows.size() != weights.size()) {
    throw std::invalid_argument("sweep pooling: " + std::to_string(rows.size()) +
                                " rows for " + std::to_string(weights.size()) + " weights");
  }
  double total = 0.0;
  for (double w : weights) total += w;
  double value = 0.0, var = 0.0;
  for (std::size_t e = 0; e < rows.size(); ++e) {
    const double w = weights[e] / total;
    const nlohmann::ordered_json& r = rows[e];
    value += w * r.at(key).get<double>();
    const auto& ci = r.at(key + "_ci95");
    const std::int64_t n = r.value("pairs", std::int64_t{0});
    const double lo = JsonNumberOr(ci.at(0), -INFINITY), hi = JsonNumberOr(ci.at(1), INFINITY);
    double se = INFINITY;
    if (n >= 2 && std::isfinite(lo) && std::isfinite(hi)) {
      se = 0.5 * (hi - lo) / stats::StudentTQuantile(0.975, static_cast<double>(n - 1));
    }
    var += w * w * se * se;
  }
  PooledValue out;
  out.value = value;
  out.se = std::sqrt(var);
  out.lo = value - kZ95 * out.se;
  out.hi = value + kZ95 * out.se;
  return out;
}

BestOfGroup BestInGroup(const std::string& param, const std::vector<int>& group,
                        const std::vector<double>& x, const std::vector<PooledValue>& pooled,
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
  for (int p : b.points) {
    const double gap = pooled[b.best].value - pooled[p].value;
    const double se = std::hypot(pooled[b.best].se, pooled[p].se);
    if (p == b.best || !(gap >= kZ95 * se)) {  // an infinite se keeps the point in
      b.within_noise.push_back(p);
      b.lo = std::min(b.lo, x[p]);
      b.hi = std::max(b.hi, x[p]);
    }
    resolutions.push_back(kZ95 * std::sqrt(2.0) * pooled[p].se);
  }
  std::sort(resolutions.begin(), resolutions.end());
  const std::size_t n = resolutions.size();
  b.resolution = n % 2 == 1 ? resolutions[n / 2]
                            : 0.5 * (resolutions[n / 2 - 1] + resolutions[n / 2]);
  b.on_bound = b.points.size() > 1 &&
               (b.best == b.points.front() || b.best == b.points.back());
  b.mark = mark;
  b.mark_inside = mark && *mark >= b.lo && *mark <= b.hi;
  return b;
}

nlohmann::ordered_json PooledJson(const PooledValue& v) {
  auto num = [](double d) -> nlohmann::ordered_json {
    if (std::isfinite(d)) return d;
    return nullptr;
  };
  return {{"value", v.value}, {"ci95", {num(v.lo), num(v.hi)}}, {"se", num(v.se)}};
}

nlohmann::ordered_json BestJson(const BestOfGroup& b) {
  nlohmann::ordered_json j;
  j["param"] = b.param;
  j["best"] = {{"value", b.best_value}, {"point", b.best}, {"result", PooledJson(b.best_result)}};
  j["within_noise"] = {{"points", b.within_noise}, {"range", {b.lo, b.hi}}};
  j["on_bound"] = b.on_bound;
  j["resolution"] = std::isfinite(b.resolution) ? nlohmann::ordered_json(b.resolution)
                                                : nlohmann::ordered_json(nullptr);
  j["mark"] = b.mark ? nlohmann::ordered_json(*b.mark) : nlohmann::ordered_json(nullptr);
  j["mark_inside"] = b.mark_inside;
  return j;
}

}  // namespace pitchlab
