// Synthetic objectives on the unit box and a driver loop that plays the part of the
// tuning driver (ask, evaluate with noise, tell, re-evaluate), for the optimizer tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "base/rng.h"
#include "optimizer/optimizer.h"

namespace pitchlab::testing {

using Objective = std::function<double(const std::vector<double>&)>;

// Sphere sum (x_i - x*_i)^2 with x = 10 u - 5 (the box [-5, 5]^d) and its minimum 0
// at u = optimum.
inline Objective Sphere(std::vector<double> optimum) {
  return [optimum](const std::vector<double>& u) {
    double f = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double d = 10.0 * (u[i] - optimum[i]);
      f += d * d;
    }
    return f;
  };
}

// Rosenbrock sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2 with x = 4 u - 2 (the box
// [-2, 2]^d); minimum 0 at x = 1, i.e. u = 0.75.
inline double Rosenbrock(const std::vector<double>& u) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < u.size(); ++i) {
    const double x = 4.0 * u[i] - 2.0, y = 4.0 * u[i + 1] - 2.0;
    f += 100.0 * (y - x * x) * (y - x * x) + (1.0 - x) * (1.0 - x);
  }
  return f;
}

// Rastrigin 10 d + sum (z_i^2 - 10 cos(2 pi z_i)), z = 10.24 u - 5.12 - 1.3 (the box
// [-5.12, 5.12]^d, optimum shifted to x = 1.3 so the box centre is not the answer);
// about 11^d local minima, global minimum 0.
inline double Rastrigin(const std::vector<double>& u) {
  double f = 10.0 * static_cast<double>(u.size());
  for (double ui : u) {
    const double z = 10.24 * ui - 5.12 - 1.3;
    f += z * z - 10.0 * std::cos(2.0 * std::numbers::pi * z);
  }
  return f;
}

struct LoopSettings {
  double noise_sd = 0.0;  // Gaussian noise added to every evaluation
  std::uint64_t noise_seed = 1;
  int reeval_every = 0;   // re-evaluate the incumbent after every this many
                          // asked evaluations (0 = never)
  int final_leaders = 0;  // at the end, re-evaluate this many leaders ...
  int final_reevals = 0;  // ... this many times each (and the incumbent)
};

struct LoopResult {
  std::int64_t asked = 0;          // evaluations the optimizer asked for
  std::int64_t reevaluations = 0;  // extra evaluations the driver spent
  double best_seen = 0.0;          // lowest noiseless value among asked candidates
  std::vector<double> recommendation;
  std::vector<std::vector<double>> trace;  // every asked point, in order
};

// Runs `opt` to completion on `f` (plus noise), like the tuning driver would.
inline LoopResult RunLoop(Optimizer& opt, const Objective& f,
                          const LoopSettings& s = {}) {
  Rng noise(s.noise_seed);
  auto evaluate = [&](const std::vector<double>& x) {
    return Evaluation{f(x) + (s.noise_sd > 0.0 ? s.noise_sd * noise.Gaussian() : 0.0),
                      0.0, 1};
  };
  LoopResult r;
  r.best_seen = std::numeric_limits<double>::infinity();
  std::int64_t next_reeval = s.reeval_every;
  while (!opt.Done()) {
    const std::vector<Candidate> batch = opt.Ask();
    if (batch.empty()) break;
    std::vector<Evaluation> evals;
    for (const auto& c : batch) {
      evals.push_back(evaluate(c.x));
      r.best_seen = std::min(r.best_seen, f(c.x));
      r.trace.push_back(c.x);
    }
    opt.Tell(batch, evals);
    if (s.reeval_every > 0 && opt.asked() >= next_reeval) {
      next_reeval = opt.asked() + s.reeval_every;
      const Candidate inc = opt.Incumbent();
      opt.Tell({inc}, {evaluate(inc.x)});
      ++r.reevaluations;
    }
  }
  if (s.final_reevals > 0) {
    std::vector<Candidate> finalists =
        opt.Leaders(static_cast<std::size_t>(s.final_leaders));
    finalists.push_back(opt.Incumbent());
    for (int k = 0; k < s.final_reevals; ++k) {
      for (const auto& c : finalists) {
        opt.Tell({c}, {evaluate(c.x)});
        ++r.reevaluations;
      }
    }
  }
  r.asked = opt.asked();
  r.recommendation = opt.Recommendation();
  return r;
}

}  // namespace pitchlab::testing
