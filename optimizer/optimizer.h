// The ask/tell optimizer interface (libcmaes style: the caller owns evaluation, so a
// whole batch can be evaluated in parallel, e.g. on the batch runner) and the registry
// of algorithms by name.
//
// Conventions, for every algorithm:
//   - Points are NORMALIZED: x in the unit box [0,1]^d, one coordinate per dimension of
//     a SearchSpace (search_space.h maps them to real parameter values).
//   - Values are MINIMIZED. A driver that maximizes a score (goal difference, points,
//     Elo) tells value = -score.
//   - Deterministic: the same options (seed included) and the same told values give
//     the same sequence of candidates, bit for bit. Every seed, 0 included, is a plain
//     seed; nothing reads a clock.
//
// The loop a driver runs:
//   auto opt = MakeOptimizer("cmaes", options);
//   while (!opt->Done()) {
//     auto batch = opt->Ask();                 // evaluate these, in parallel, on the
//     opt->Tell(batch, Evaluate(batch));       // same seeds (common random numbers)
//     Candidate inc = opt->Incumbent();        // noise: re-evaluate the incumbent
//     opt->Tell({inc}, {Evaluate(inc, fresh seeds)});
//   }
//   std::vector<double> best = opt->Recommendation();
// Tell accepts any candidate the optimizer ever handed out (from Ask, Incumbent or
// Leaders); evaluations accumulate per candidate id. The algorithm itself is updated
// once every candidate of the current Ask batch has been told at least once, with
// each candidate's pooled mean at that moment (so a candidate may be told several
// partial results, e.g. while racing).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/evaluation_archive.h"

namespace pitchlab {

struct Candidate {
  std::vector<double> x;  // normalized point in [0,1]^d
  std::int64_t id = -1;   // identifies this point in the optimizer's archive
};

struct OptimizerOptions {
  int dimension = 0;            // d >= 1
  std::int64_t budget = 0;      // candidates Ask may hand out in total (>= 1); Tells of
                                // re-evaluations (Incumbent, Leaders) do not count
  std::uint64_t seed = 0;       // any value; 0 is an ordinary seed
  std::vector<double> initial;  // start point, normalized; empty = box centre (0.5 ...)
  double step = 0.3;   // initial step size, normalized, in (0, 1]: CMA-ES sigma0,
                       // NLopt's initial step, SPSA's final perturbation c_end
  int population = 0;  // candidates per Ask; 0 = the algorithm's default
  // Recommendation() considers only candidates with at least this many evaluations
  // (>= 1; the default 2 means "re-evaluated at least once").
  int recommend_min_evaluations = 2;
  // Algorithm-specific options (documented with each algorithm; unknown keys are an
  // error naming every known key).
  std::map<std::string, std::string> algorithm_options;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  // The next batch of candidates to evaluate; empty once Done(). Throws
  // std::logic_error while the previous batch has not been told completely.
  std::vector<Candidate> Ask();
  // Reports evaluations (one per candidate, same order). Throws std::invalid_argument,
  // changing nothing, for mismatched sizes, unknown ids, a point that differs from the
  // one handed out under that id, or an invalid Evaluation.
  void Tell(const std::vector<Candidate>& candidates,
            const std::vector<Evaluation>& evaluations);
  // No batch pending and either the budget is spent or the algorithm has stopped.
  bool Done() const;

  // The best point found: the lowest pooled mean among candidates with at least
  // recommend_min_evaluations evaluations (never the luckiest single sample); before
  // any candidate qualifies, the algorithm's incumbent.
  std::vector<double> Recommendation() const;
  // The algorithm's current best guess (CMA-ES: the distribution mean; SPSA: theta;
  // others: the best pooled mean so far, or the start point) as a candidate to
  // re-evaluate on fresh seeds. Same point => same id.
  Candidate Incumbent();
  // Up to k evaluated candidates with the lowest pooled means (best first): the ones
  // worth re-evaluating before trusting Recommendation().
  std::vector<Candidate> Leaders(std::size_t k) const;

  virtual std::string Name() const = 0;  // the registry name
  // The candidates one step of the algorithm asks for at once when the budget does not
  // cut the batch: CMA-ES its population lambda (population, or its default times
  // popsize_factor), SPSA 2 (theta +- c), random its batch (population, default 10),
  // grid its batch (at most the grid's points when `points` is given), NLopt 1. It
  // depends on the options, never on the budget, so a driver can compute the smallest
  // budget that pays for one step before it runs (experiments/tune/tune_def.h).
  virtual std::int64_t StepCandidates() const = 0;
  const EvaluationArchive& archive() const { return archive_; }
  std::int64_t asked() const { return asked_; }  // candidates handed out by Ask
  const OptimizerOptions& options() const { return options_; }

 protected:
  // Validates the common options (std::invalid_argument naming the field).
  explicit Optimizer(const OptimizerOptions& options);

  std::int64_t remaining_budget() const { return options_.budget - asked_; }
  // The start point: options().initial, or the box centre.
  std::vector<double> InitialPoint() const;

  // Algorithm hooks. NextBatch returns at most remaining_budget() points in [0,1]^d
  // (empty = nothing more to ask); Update receives that batch in the same order with
  // each point's pooled mean value.
  virtual std::vector<std::vector<double>> NextBatch() = 0;
  virtual void Update(const std::vector<std::vector<double>>& points,
                      const std::vector<double>& values) = 0;
  virtual bool Finished() const { return false; }
  // Default: the best pooled mean so far (any number of evaluations), else the start.
  virtual std::vector<double> CurrentBest() const;

 private:
  OptimizerOptions options_;
  EvaluationArchive archive_;
  std::vector<std::int64_t> pending_;  // ids of the current batch, in Ask order
  std::vector<bool> pending_told_;
  std::int64_t asked_ = 0;
  bool exhausted_ = false;  // NextBatch returned nothing: the algorithm has ended
};

// The registry: each algorithm registers itself by name in its own .cc file
// (PITCHLAB_REGISTER_OPTIMIZER), as strategies and experiment kinds do; the optimizer
// library is linked whole so that the linker keeps those registrations.
using OptimizerFactory = std::unique_ptr<Optimizer> (*)(const std::string& name,
                                                        const OptimizerOptions& options);
// Registers `make` under `name` (at static initialization). Two algorithms of one name
// are a programming error (std::logic_error).
bool RegisterOptimizer(const std::string& name, OptimizerFactory make);

// Creates an algorithm by registry name (see OptimizerNames()). Throws
// std::invalid_argument for an unknown name (listing every allowed name) or invalid
// options.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& name,
                                         const OptimizerOptions& options);
// Every registry name, sorted: cmaes, grid, nlopt_gn_crs2_lm, nlopt_gn_direct_l,
// nlopt_gn_esch, nlopt_gn_isres, nlopt_gn_mlsl, nlopt_ln_bobyqa, nlopt_ln_cobyla,
// nlopt_ln_neldermead, nlopt_ln_sbplx, random, spsa.
std::vector<std::string> OptimizerNames();

#define PITCHLAB_REGISTER_OPTIMIZER(name, Type)                                         \
  [[maybe_unused]] static const bool kRegistered##Type = ::pitchlab::RegisterOptimizer( \
      name,                                                                             \
      [](const std::string&, const ::pitchlab::OptimizerOptions& o)                     \
          -> std::unique_ptr<::pitchlab::Optimizer> {                                   \
        return std::make_unique<Type>(o);                                               \
      })

}  // namespace pitchlab
