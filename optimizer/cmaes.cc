#include "optimizer/cmaes.h"

#include <algorithm>
#include <cmath>

#include "base/seed_streams.h"
#include "optimizer/option_reader.h"

namespace pitchlab {

double ReflectIntoUnit(double g) {
  const double t = g - 2.0 * std::floor(g / 2.0);  // in [0, 2)
  return t <= 1.0 ? t : 2.0 - t;
}

CmaesOptimizer::CmaesOptimizer(const OptimizerOptions& options)
    : Optimizer(options), rng_(SeedFor(options.seed, kCmaesStream)) {
  OptionReader reader("cmaes", options.algorithm_options);
  const std::string mode = reader.Choice("restarts", "ipop", {"none", "ipop", "bipop"});
  mode_ = mode == "none" ? Restarts::kNone
                         : (mode == "bipop" ? Restarts::kBipop : Restarts::kIpop);
  const double popsize_factor = reader.Double("popsize_factor", 1.0, 1.0, 1e4);
  ipop_factor_ = reader.Double("ipop_factor", 2.0, 1.0, 100.0);
  max_restarts_ = static_cast<int>(reader.Int("max_restarts", 9, 0, 1000));
  settings_.tol_x = reader.Double("tolx", 1e-11, 0.0, 1.0);
  settings_.tol_fun = reader.Double("tolfun", 1e-12, 0.0, 1e300);
  reader.CheckAllUsed();

  const int base =
      options.population > 0 ? options.population : DefaultCmaLambda(options.dimension);
  default_lambda_ = std::max(2, static_cast<int>(std::floor(base * popsize_factor)));
  step_lambda_ = default_lambda_;
  if (options.budget < 2) {
    finished_ = true;     // CMA-ES needs at least two candidates per generation
    default_lambda_ = 2;  // (cutting it to the budget would make a run of one: refused)
  } else {
    default_lambda_ =
        static_cast<int>(std::min<std::int64_t>(default_lambda_, options.budget));
  }
  settings_.lambda = default_lambda_;
  last_large_lambda_ = default_lambda_;

  const std::vector<double> start = InitialPoint();
  run_ = std::make_unique<CmaRun>(
      Eigen::Map<const Eigen::VectorXd>(start.data(), options.dimension), options.step,
      settings_);
}

std::vector<std::vector<double>> CmaesOptimizer::NextBatch() {
  if (finished_ || run_->lambda() > remaining_budget()) {
    finished_ = true;
    return {};
  }
  const Eigen::MatrixXd& samples = run_->Sample(rng_);
  std::vector<std::vector<double>> batch(static_cast<std::size_t>(samples.cols()));
  for (Eigen::Index k = 0; k < samples.cols(); ++k) {
    auto& x = batch[static_cast<std::size_t>(k)];
    x.resize(static_cast<std::size_t>(samples.rows()));
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
      x[static_cast<std::size_t>(i)] = ReflectIntoUnit(samples(i, k));
    }
  }
  return batch;
}

void CmaesOptimizer::Update(const std::vector<std::vector<double>>& /*points*/,
                            const std::vector<double>& values) {
  run_->Update(values);
  (current_is_small_ ? used_small_ : used_large_) += run_->lambda();
  // Keep the mean within [-1, 1): shifting by whole periods of T changes nothing.
  Eigen::VectorXd shift = Eigen::VectorXd::Zero(run_->mean().size());
  for (Eigen::Index i = 0; i < shift.size(); ++i) {
    shift[i] = -2.0 * std::floor((run_->mean()[i] + 1.0) / 2.0);
  }
  if (!shift.isZero()) run_->ShiftMean(shift);

  if (!run_->stop_reason().empty()) {
    if (MayRestart()) {
      StartNextRun();
    } else {
      finished_ = true;
    }
  }
  if (!finished_ && run_->lambda() > remaining_budget()) finished_ = true;
}

bool CmaesOptimizer::NextRunIsSmall() const {
  return mode_ == Restarts::kBipop && large_runs_ > 0 && used_small_ < used_large_;
}

bool CmaesOptimizer::MayRestart() const {
  switch (mode_) {
    case Restarts::kNone:
      return false;
    case Restarts::kIpop:
      return restarts_ < max_restarts_;
    case Restarts::kBipop:
      // Hansen 2009: max_restarts counts the large-population runs (each doubles the
      // population); small runs are limited only by their share of the evaluations.
      return NextRunIsSmall() || large_runs_ < max_restarts_;
  }
  return false;
}

void CmaesOptimizer::StartNextRun() {
  ++restarts_;
  const int n = options().dimension;
  double sigma = options().step;
  int lambda;
  if (mode_ == Restarts::kIpop) {
    lambda = static_cast<int>(std::floor(last_large_lambda_ * ipop_factor_));
    last_large_lambda_ = lambda;
    current_is_small_ = false;
  } else {
    // BIPOP: the regime that has spent fewer evaluations runs next.
    if (NextRunIsSmall()) {
      const double u = rng_.Uniform();
      const double ratio =
          0.5 * last_large_lambda_ / static_cast<double>(default_lambda_);
      lambda = std::max(
          2, static_cast<int>(std::floor(default_lambda_ * std::pow(ratio, u * u))));
      sigma = options().step * std::pow(10.0, -2.0 * u);
      current_is_small_ = true;
    } else {
      ++large_runs_;
      lambda = static_cast<int>(
          std::floor(default_lambda_ * std::pow(ipop_factor_, large_runs_)));
      last_large_lambda_ = lambda;
      current_is_small_ = false;
    }
  }
  Eigen::VectorXd start(n);
  for (int i = 0; i < n; ++i) start[i] = rng_.Uniform();
  CmaRunSettings settings = settings_;
  settings.lambda = std::max(2, lambda);
  run_ = std::make_unique<CmaRun>(start, sigma, settings);
}

std::vector<double> CmaesOptimizer::CurrentBest() const {
  const Eigen::VectorXd& m = run_->mean();
  std::vector<double> x(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    x[static_cast<std::size_t>(i)] = ReflectIntoUnit(m[i]);
  }
  return x;
}

namespace {
PITCHLAB_REGISTER_OPTIMIZER("cmaes", CmaesOptimizer);
}  // namespace

}  // namespace pitchlab
