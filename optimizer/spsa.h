// "spsa": simultaneous perturbation stochastic approximation as fishtest runs it
// (official-stockfish/fishtest, server/fishtest/spsa_handler.py and spsa_workflow.py),
// in normalized coordinates.
//
// With N = budget / 2 iterations (each asks one pair) and, per fishtest,
//   A = A_ratio * N,  c = c_end * N^gamma,  a = r_end * c_end^2 * (A + N)^alpha,
// iteration k = 1, 2, ... uses
//   c_k = c / k^gamma,  R_k = a / (A + k)^alpha / c_k^2,  Delta_i = +-1 (fair coin),
// asks the pair x+ = clip(theta + c_k Delta) and x- = clip(theta - c_k Delta)
// (clip to [0,1], as fishtest clips to [min, max]) and, told their values, moves
//   theta <- clip(theta + R_k c_k result Delta),  result = value(x-) - value(x+).
// `result` plays the role of fishtest's wins - losses of the "+" side over the pair
// (positive when x+ is better, since values are minimized); so the step is
// a_k / c_k * result * Delta, twice the textbook SPSA step with gain a_k.
// c_end is the final perturbation and r_end * c_end * |result| the final step: r_end
// must suit the scale of the values (fishtest's 0.002 is meant for results in game
// points, |result| <= 2 per pair).
//
// Algorithm options: c_end (default options.step), r_end (default 0.002),
// A_ratio (default 0.1), alpha (0.602), gamma (0.101). The incumbent is theta.
#pragma once

#include <string>
#include <vector>

#include "base/rng.h"
#include "optimizer/optimizer.h"

namespace pitchlab {

class SpsaOptimizer : public Optimizer {
 public:
  explicit SpsaOptimizer(const OptimizerOptions& options);
  std::string Name() const override { return "spsa"; }
  std::int64_t StepCandidates() const override { return 2; }  // theta + c, theta - c

  const std::vector<double>& theta() const { return theta_; }
  std::int64_t iteration() const { return k_; }  // completed iterations

 protected:
  std::vector<std::vector<double>> NextBatch() override;
  void Update(const std::vector<std::vector<double>>& points,
              const std::vector<double>& values) override;
  bool Finished() const override { return remaining_budget() < 2; }
  std::vector<double> CurrentBest() const override { return theta_; }

 private:
  double ck() const;
  double Rk() const;

  Rng rng_;
  std::vector<double> theta_;
  std::vector<double> flip_;  // Delta of the pending pair
  double a_ = 0, c_ = 0, big_a_ = 0, alpha_ = 0, gamma_ = 0;
  std::int64_t k_ = 0;
};

}  // namespace pitchlab
