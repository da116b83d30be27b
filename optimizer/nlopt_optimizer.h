// NLopt's derivative-free algorithms behind the ask/tell interface.
//
// NLopt calls an objective (push); ask/tell is pull. The bridge runs nlopt::opt::optimize
// in a dedicated thread whose objective hands the point to Ask() and blocks until
// Tell() delivers its value: one candidate per Ask. The two threads strictly take
// turns (whenever Ask, Tell or Done returns, the NLopt thread is blocked in the
// objective or has finished), so the sequence of candidates depends only on the seed
// and the told values. Destroying the optimizer early wakes the objective, which
// throws nlopt::forced_stop; NLopt unwinds and the thread is joined.
//
// Determinism: the stochastic algorithms (CRS2, ISRES, ESCH, MLSL) draw from NLopt's
// own Mersenne Twister, which nlopt_srand seeds. In NLopt's source that state is a
// static marked THREADLOCAL, and Debian's libnlopt0 2.7.1 is built with it thread-local
// (the library has a TLS segment of exactly that size), so seeding from inside the
// dedicated thread, right before optimize, gives every optimizer its own stream; the
// determinism test interleaves two optimizers to check it. The seeding call itself is
// guarded by a process-wide mutex; with a non-thread-local build that mutex would not
// be enough and concurrent stochastic NLopt optimizers would not be reproducible.
//
// Names: nlopt_ln_cobyla, nlopt_ln_bobyqa, nlopt_ln_sbplx, nlopt_ln_neldermead (local);
// nlopt_gn_direct_l, nlopt_gn_crs2_lm, nlopt_gn_isres, nlopt_gn_esch, nlopt_gn_mlsl
// (global). Every algorithm gets the box [0,1]^d, the start point, options.step as
// initial step, maxeval = budget and, if > 0, options.population.
// Algorithm options: xtol_rel, xtol_abs, ftol_rel, ftol_abs (NLopt's stopping
// tolerances, normalized units, 0 = off, the default: noisy values defeat them).
// nlopt_gn_mlsl only: local (default nlopt_ln_bobyqa; any of the four local names),
// local_xtol_rel (default 1e-4), local_ftol_abs (default 0), local_maxeval (default
// 0 = none) - the stopping rules of each local search.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optimizer/optimizer.h"

namespace pitchlab {

class NloptOptimizer : public Optimizer {
 public:
  // Throws std::invalid_argument for a name outside NloptOptimizerNames() or invalid
  // options.
  NloptOptimizer(const std::string& name, const OptimizerOptions& options);
  ~NloptOptimizer() override;
  std::string Name() const override { return name_; }
  std::int64_t StepCandidates() const override { return 1; }  // one point per Ask

  // How NLopt ended ("" while running): success, stopval, ftol, xtol, maxeval,
  // roundoff_limited, forced_stop.
  std::string end_reason() const;

 protected:
  std::vector<std::vector<double>> NextBatch() override;
  void Update(const std::vector<std::vector<double>>& points,
              const std::vector<double>& values) override;
  bool Finished() const override;

 private:
  struct Bridge;
  std::string name_;
  std::unique_ptr<Bridge> bridge_;
};

std::vector<std::string> NloptOptimizerNames();

}  // namespace pitchlab
