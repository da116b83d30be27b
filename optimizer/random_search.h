// Controls: "random" (uniform sampling of the box) and "grid" (full factorial design).
// Neither learns anything; they are the baselines a real optimizer has to beat, and
// the grid doubles as a sweep.
//
// random: batches of options.population points (default 10), each coordinate
//         uniform in [0, 1), drawn from pitchlab::Rng seeded by options.seed. No
//         algorithm options.
// grid:   option points (points per dimension, >= 1; default the largest p >= 2 with
//         p^d <= budget). Coordinates i / (p - 1), i = 0..p-1 (0.5 when p = 1), so
//         the grid includes the faces. Points come in lexicographic order (the last
//         dimension varies fastest), options.population per batch (default 10); the
//         grid ends after p^d points, or earlier when the budget is smaller.
// The incumbent of both is the best pooled mean so far.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/rng.h"
#include "optimizer/optimizer.h"

namespace pitchlab {

class RandomSearch : public Optimizer {
 public:
  explicit RandomSearch(const OptimizerOptions& options);
  std::string Name() const override { return "random"; }
  std::int64_t StepCandidates() const override { return batch_; }

 protected:
  std::vector<std::vector<double>> NextBatch() override;
  void Update(const std::vector<std::vector<double>>&,
              const std::vector<double>&) override {}

 private:
  Rng rng_;
  int batch_;
};

class GridSearch : public Optimizer {
 public:
  explicit GridSearch(const OptimizerOptions& options);
  std::string Name() const override { return "grid"; }
  // Its batch, or the whole grid when `points` is given and the grid is smaller.
  std::int64_t StepCandidates() const override { return step_; }
  int points_per_dimension() const { return points_; }
  std::int64_t total_points() const { return total_; }

 protected:
  std::vector<std::vector<double>> NextBatch() override;
  void Update(const std::vector<std::vector<double>>&,
              const std::vector<double>&) override {}
  bool Finished() const override { return next_ >= total_; }

 private:
  int points_;
  int batch_;
  std::int64_t total_;  // min(points^d, budget)
  std::int64_t next_ = 0;
  std::int64_t step_ = 0;  // StepCandidates()
};

}  // namespace pitchlab
