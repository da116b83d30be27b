// The few distribution functions the statistics need, written here because Boost is not
// available: the standard normal CDF and quantile, and Student's t CDF and quantile.
// All are pure, deterministic functions of their arguments (no tables built at run
// time, no global state).
//
// Accuracy (checked in tests/experiments/stats/stats_distributions_test.cc):
// - NormalCdf: 0.5 * erfc(-x / sqrt 2) from the C library; relative error ~1e-15, also
//   far in the tails (no cancellation, unlike 0.5 * (1 + erf)).
// - NormalQuantile: Acklam's rational approximation (relative error < 1.15e-9) followed
//   by one Halley step on NormalCdf, which brings it to ~1e-15 relative error for
//   p in [1e-300, 1 - 1e-16].
// - RegularizedIncompleteBeta: continued fraction (modified Lentz), ~1e-13 absolute for
//   parameters below ~100; both parameters large (say 1e5) cost digits (~1e-10).
// - StudentTCdf: the incomplete beta with x, 1 - x and their logs formed directly from
//   t and dof: ~1e-15 absolute up to dof 300, 1e-14 at 3e3, 1e-12 at 1e6.
// - StudentTQuantile: closed forms for 1 and 2 degrees of freedom, otherwise bisection
//   on the CDF until the bracket stops shrinking. Against the Cornish-Fisher expansion
//   t_{0.975} is right to ~1e-11 relative at dof 1e6 and ~1e-9 at 1e8.
#pragma once

namespace pitchlab::stats {

// P(Z <= x) for a standard normal Z. x may be +-infinity; NaN throws.
double NormalCdf(double x);

// The x with NormalCdf(x) = p. p = 0 gives -infinity and p = 1 gives +infinity;
// p outside [0, 1] or NaN throws std::invalid_argument.
double NormalQuantile(double p);

// I_x(a, b), the regularized incomplete beta function, for a > 0, b > 0, x in [0, 1].
double RegularizedIncompleteBeta(double a, double b, double x);

// P(T <= t) for Student's t with `dof` degrees of freedom (dof > 0, need not be an
// integer).
double StudentTCdf(double t, double dof);

// The t with StudentTCdf(t, dof) = p; p in (0, 1), dof > 0.
double StudentTQuantile(double p, double dof);

}  // namespace pitchlab::stats
