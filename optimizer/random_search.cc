#include "optimizer/random_search.h"

#include <algorithm>
#include <cmath>

#include "base/seed_streams.h"
#include "optimizer/option_reader.h"

namespace pitchlab {
namespace {

constexpr int kDefaultBatch = 10;

// p^d, saturating at `cap` (the budget) so large grids cannot overflow.
std::int64_t PowCapped(std::int64_t p, int d, std::int64_t cap) {
  std::int64_t r = 1;
  for (int i = 0; i < d; ++i) {
    if (r > cap / p) return cap;
    r *= p;
  }
  return std::min(r, cap);
}

}  // namespace

RandomSearch::RandomSearch(const OptimizerOptions& options)
    : Optimizer(options), rng_(SeedFor(options.seed, kRandomSearchStream)) {
  OptionReader("random", options.algorithm_options).CheckAllUsed();
  batch_ = options.population > 0 ? options.population : kDefaultBatch;
}

std::vector<std::vector<double>> RandomSearch::NextBatch() {
  const auto n = std::min<std::int64_t>(batch_, remaining_budget());
  std::vector<std::vector<double>> batch(static_cast<std::size_t>(n));
  for (auto& x : batch) {
    x.resize(static_cast<std::size_t>(options().dimension));
    for (double& u : x) u = rng_.Uniform();
  }
  return batch;
}

GridSearch::GridSearch(const OptimizerOptions& options) : Optimizer(options) {
  const int d = options.dimension;
  // The largest p >= 2 with p^d <= budget: start from the real root, then correct it.
  const double root = std::pow(static_cast<double>(options.budget), 1.0 / d);
  std::int64_t fallback =
      std::clamp<std::int64_t>(static_cast<std::int64_t>(root), 2, 1000000);
  while (fallback < 1000000 &&
         PowCapped(fallback + 1, d, options.budget + 1) <= options.budget) {
    ++fallback;
  }
  while (fallback > 2 && PowCapped(fallback, d, options.budget + 1) > options.budget)
    --fallback;
  OptionReader reader("grid", options.algorithm_options);
  points_ = static_cast<int>(reader.Int("points", fallback, 1, 1000000));
  reader.CheckAllUsed();
  batch_ = options.population > 0 ? options.population : kDefaultBatch;
  total_ = PowCapped(points_, d, options.budget);
  // Without `points` the grid grows with the budget: the batch alone is budget-free.
  step_ = options.algorithm_options.contains("points")
              ? PowCapped(points_, d, batch_)
              : static_cast<std::int64_t>(batch_);
}

std::vector<std::vector<double>> GridSearch::NextBatch() {
  const int d = options().dimension;
  const auto n = std::min<std::int64_t>(
      {static_cast<std::int64_t>(batch_), remaining_budget(), total_ - next_});
  std::vector<std::vector<double>> batch;
  for (std::int64_t k = 0; k < n; ++k, ++next_) {
    std::vector<double> x(static_cast<std::size_t>(d));
    std::int64_t index = next_;
    for (int i = d - 1; i >= 0; --i) {
      const std::int64_t digit = index % points_;
      index /= points_;
      x[static_cast<std::size_t>(i)] =
          points_ == 1 ? 0.5 : static_cast<double>(digit) / (points_ - 1);
    }
    batch.push_back(std::move(x));
  }
  return batch;
}

namespace {
PITCHLAB_REGISTER_OPTIMIZER("random", RandomSearch);
PITCHLAB_REGISTER_OPTIMIZER("grid", GridSearch);
}  // namespace

}  // namespace pitchlab
