// "cmaes": CMA-ES (cma_run.h) in the normalized box, with IPOP or BIPOP restarts.
//
// Box: the search runs in unbounded coordinates g and each candidate is the mirror
// image of its sample in [0,1]: T(g) = g mod 2 folded onto [0,1] (reflection at every
// face, period 2). The algorithm itself is untouched (it sees f(T(g))), every
// candidate is feasible, and an optimum on a face is approached from both sides. The
// mean is shifted by whole periods (T is unchanged) so it stays in [-1, 1).
//
// Restarts (option restarts):
//   none  - one run; the optimizer is Done when a stopping criterion fires.
//   ipop  - (default) Auger & Hansen 2005: after each stop, restart from a uniformly
//           random point with sigma0 and the population doubled (ipop_factor).
//   bipop - Hansen 2009: interlaces the IPOP regime (lambda_large = 2^k lambda_def,
//           sigma0) with a small-population regime
//           lambda_s = floor(lambda_def (lambda_large / (2 lambda_def))^(U^2)),
//           sigma_s = sigma0 * 10^(-2U), U uniform in [0,1); the regime that has used
//           fewer evaluations so far runs next (the first run counts as large).
//           max_restarts counts the large-population runs only (Hansen's budget rule:
//           the small regime is limited by its share of the evaluations), so BIPOP
//           keeps restarting until the large regime has doubled max_restarts times.
//   A generation (or restart) whose population does not fit in the remaining budget
//   ends the search, so up to lambda - 1 evaluations of the budget may stay unused.
//
// Noise: options.population (or popsize_factor, multiplying the default lambda) sets a
// larger population, which averages noise over more samples. The incumbent is the
// distribution mean T(m) (under noise a better estimate than any single sample); a
// driver re-evaluates it through Optimizer::Incumbent(). Ranking uses each
// candidate's pooled mean, so a driver may also re-evaluate batch members before the
// batch is complete.
//
// Algorithm options: restarts=none|ipop|bipop, popsize_factor (>= 1, default 1),
// ipop_factor (default 2), max_restarts (default 9: IPOP restarts, or BIPOP's
// large-population restarts), tolx (1e-11), tolfun (1e-12).
// options.step is sigma0 (normalized, so 0.3 means 30 % of every range).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "base/rng.h"
#include "optimizer/cma_run.h"
#include "optimizer/optimizer.h"

namespace pitchlab {

class CmaesOptimizer : public Optimizer {
 public:
  explicit CmaesOptimizer(const OptimizerOptions& options);
  std::string Name() const override { return "cmaes"; }
  std::int64_t StepCandidates() const override { return step_lambda_; }

  // For tests and traces.
  const CmaRun& run() const { return *run_; }
  int restarts() const { return restarts_; }

 protected:
  std::vector<std::vector<double>> NextBatch() override;
  void Update(const std::vector<std::vector<double>>& points,
              const std::vector<double>& values) override;
  bool Finished() const override { return finished_; }
  std::vector<double> CurrentBest() const override;

 private:
  enum class Restarts { kNone, kIpop, kBipop };
  bool NextRunIsSmall() const;  // BIPOP's next run is in the small-population regime
  bool MayRestart() const;      // a stopped run may be followed by another
  void StartNextRun();

  Restarts mode_ = Restarts::kIpop;
  CmaRunSettings settings_;
  int default_lambda_ = 0;  // lambda of the first run
  int step_lambda_ = 2;     // lambda of the first run before the budget cuts it
  double ipop_factor_ = 2.0;
  int max_restarts_ = 9;
  Rng rng_;
  std::unique_ptr<CmaRun> run_;
  int restarts_ = 0;
  int large_runs_ = 0;             // BIPOP: runs in the large-population regime
  int last_large_lambda_ = 0;      // IPOP/BIPOP: lambda of the last large run
  bool current_is_small_ = false;  // BIPOP: regime of the current run
  std::int64_t used_large_ = 0, used_small_ = 0;  // BIPOP budgets spent
  bool finished_ = false;
};

// T(g): the reflection of g into [0, 1].
double ReflectIntoUnit(double g);

}  // namespace pitchlab
