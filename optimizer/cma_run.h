// One run of CMA-ES (no restarts, no box): sampling, the update and the stopping
// criteria of N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772
// (2016), with the tutorial's default parameters (Table 1 and eqs. 49-58):
//   lambda = 4 + floor(3 ln n), mu = floor(lambda / 2),
//   w'_i = ln((lambda + 1) / 2) - ln i for i = 1..lambda (negative weights: active CMA),
//   c_sigma = (mu_eff + 2) / (n + mu_eff + 5),
//   d_sigma = 1 + 2 max(0, sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma,
//   c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n),
//   c_1 = 2 / ((n + 1.3)^2 + mu_eff),
//   c_mu = min(1 - c_1, 2 (mu_eff - 2 + 1 / mu_eff) / ((n + 2)^2 + mu_eff)),
//   negative weights scaled by min(alpha_mu^-, alpha_mueff^-, alpha_posdef^-), c_m = 1.
// The eigendecomposition of C is refreshed every max(1, floor(1 / (10 n (c_1 + c_mu))))
// generations (tutorial, "Implementation"). Values are minimized. The run works in
// unbounded coordinates; the box is the caller's business (see cmaes.h).
#pragma once

#include <Eigen/Dense>
#include <deque>
#include <string>
#include <vector>

#include "base/rng.h"

namespace pitchlab {

struct CmaRunSettings {
  int lambda = 0;          // 0 = the default 4 + floor(3 ln n)
  double tol_x = 1e-11;    // stop when sigma * max(|p_c|_i, sqrt(C_ii)) < tol_x for all i
  double tol_fun = 1e-12;  // stop when recent best values and the last generation's
                           // values all lie within tol_fun of each other
  double max_condition = 1e14;  // stop when cond(C) exceeds this
  double tol_up_sigma = 1e20;   // stop when sigma / sigma0 > tol_up_sigma * sqrt(max eig)
};

int DefaultCmaLambda(int n);

class CmaRun {
 public:
  // Throws std::invalid_argument for an empty mean, sigma <= 0 or lambda < 2.
  CmaRun(const Eigen::VectorXd& mean, double sigma, const CmaRunSettings& settings);

  // Samples lambda points m + sigma * B D z, z ~ N(0, I) drawn from `rng` (column k
  // of the n x lambda result is sample k).
  const Eigen::MatrixXd& Sample(Rng& rng);
  // Updates the distribution from the values of the last Sample() (same order).
  void Update(const std::vector<double>& values);

  // Empty while running; otherwise the name of the criterion that stopped the run
  // (tolx, tolfun, condition, noeffectaxis, noeffectcoord, tolupsigma).
  const std::string& stop_reason() const { return stop_reason_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  void ShiftMean(const Eigen::VectorXd& delta) { mean_ += delta; }
  double sigma() const { return sigma_; }
  int lambda() const { return lambda_; }
  int mu() const { return mu_; }
  int generation() const { return generation_; }
  const Eigen::MatrixXd& covariance() const { return c_; }

 private:
  void UpdateEigensystem();
  void CheckStop(const std::vector<double>& sorted_values);

  // Strategy parameters.
  int n_, lambda_, mu_;
  Eigen::VectorXd weights_;  // lambda weights: mu positive (sum 1), the rest negative
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  int eigen_gap_;
  CmaRunSettings settings_;
  double sigma0_;

  // State.
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  Eigen::MatrixXd c_, b_, c_inv_sqrt_;
  Eigen::VectorXd d_;  // sqrt of the eigenvalues of C
  double sigma_;
  int generation_ = 0;
  int eigen_generation_ = 0;
  Eigen::MatrixXd samples_;  // n x lambda, the last Sample()
  std::deque<double> best_history_;
  std::string stop_reason_;
};

}  // namespace pitchlab
