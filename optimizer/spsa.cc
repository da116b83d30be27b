#include "optimizer/spsa.h"

#include <algorithm>
#include <cmath>

#include "base/seed_streams.h"
#include "optimizer/option_reader.h"

namespace pitchlab {
namespace {

double Clip(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

SpsaOptimizer::SpsaOptimizer(const OptimizerOptions& options)
    : Optimizer(options), rng_(SeedFor(options.seed, kSpsaStream)) {
  OptionReader reader("spsa", options.algorithm_options);
  const double c_end = reader.Double("c_end", options.step, 1e-12, 1.0);
  const double r_end = reader.Double("r_end", 0.002, 0.0, 1e12);
  const double a_ratio = reader.Double("A_ratio", 0.1, 0.0, 1e6);
  alpha_ = reader.Double("alpha", 0.602, 0.0, 10.0);
  gamma_ = reader.Double("gamma", 0.101, 0.0, 10.0);
  reader.CheckAllUsed();

  const double n_iter = std::max<double>(1.0, static_cast<double>(options.budget / 2));
  big_a_ = a_ratio * n_iter;
  c_ = c_end * std::pow(n_iter, gamma_);
  a_ = r_end * c_end * c_end * std::pow(big_a_ + n_iter, alpha_);
  theta_ = InitialPoint();
}

double SpsaOptimizer::ck() const {
  return c_ / std::pow(static_cast<double>(k_ + 1), gamma_);
}

double SpsaOptimizer::Rk() const {
  const double c = ck();
  return a_ / std::pow(big_a_ + static_cast<double>(k_ + 1), alpha_) / (c * c);
}

std::vector<std::vector<double>> SpsaOptimizer::NextBatch() {
  if (remaining_budget() < 2) return {};
  const double c = ck();
  flip_.resize(theta_.size());
  std::vector<double> plus(theta_.size()), minus(theta_.size());
  for (std::size_t i = 0; i < theta_.size(); ++i) {
    flip_[i] = (rng_.Next() >> 63) ? 1.0 : -1.0;
    plus[i] = Clip(theta_[i] + c * flip_[i]);
    minus[i] = Clip(theta_[i] - c * flip_[i]);
  }
  return {plus, minus};
}

void SpsaOptimizer::Update(const std::vector<std::vector<double>>& /*points*/,
                           const std::vector<double>& values) {
  const double result = values[1] - values[0];  // value(x-) - value(x+)
  const double step = Rk() * ck() * result;
  for (std::size_t i = 0; i < theta_.size(); ++i) {
    theta_[i] = Clip(theta_[i] + step * flip_[i]);
  }
  ++k_;
}

namespace {
PITCHLAB_REGISTER_OPTIMIZER("spsa", SpsaOptimizer);
}  // namespace

}  // namespace pitchlab
