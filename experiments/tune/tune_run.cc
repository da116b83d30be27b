// RunTune: the ask/tell loop on played games (see tune.h for the whole picture).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "engine/base/rng.h"
#include "experiments/play/game_run.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_def.h"
#include "experiments/tune/tune_objective.h"
#include "experiments/tune/tune_outputs.h"
#include "experiments/tune/tune_space.h"
#include "experiments/tune/tune_validation.h"
#include "optimizer/optimizer.h"
#include "optimizer/racing.h"
#include "strategies/params_file.h"

namespace pitchlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Evaluation ToEvaluation(const ObjectiveEstimate& e) {
  // Optimizers minimize: tell the negated value; one pair has no known spread (0).
  return {-e.value, e.std_error, static_cast<int>(e.pairs)};
}

// Appends `b`'s pairs after `a`'s, opponent by opponent.
void AppendPairs(PairTable* a, const PairTable& b) {
  if (a->empty()) {
    *a = b;
    return;
  }
  for (std::size_t e = 0; e < b.size(); ++e)
    (*a)[e].insert((*a)[e].end(), b[e].begin(), b[e].end());
}

// The pooled (maximized-sense) value of an archive entry with a normal 95% interval.
struct Pooled {
  double value = std::numeric_limits<double>::quiet_NaN();
  double lo = -kInf, hi = kInf;
  std::int64_t samples = 0;
};
Pooled PooledValue(const Optimizer& opt, const std::vector<double>& x) {
  Pooled p;
  const auto id = opt.archive().Find(x);
  if (!id) return p;
  const RunningStats& s = opt.archive().Get(*id).stats;
  if (s.evaluations == 0) return p;
  p.value = -s.mean;
  const double se = s.StdError();
  if (std::isfinite(se)) {
    p.lo = p.value - stats::kZ95 * se;
    p.hi = p.value + stats::kZ95 * se;
  }
  p.samples = s.samples;
  return p;
}

// One tuning run: its definition resolved once (space, opponents), the optimizer and
// the games' player, and what the loop records.
class TuneLoop {
 public:
  explicit TuneLoop(const TuneDef& def)
      : def_(def), objective_(ParseTuneObjective(def.objective)), ts_(BuildTuneSpace(def)) {
    for (const TuneOpponent& o : def.opponents) {
      opponents_.push_back(MakeEntrant(o.spec, def.base_dir));
      weights_.push_back(o.weight);
    }
    start_ = MakeEntrant(ts_.DefFor(ts_.start));
    const std::int64_t m = static_cast<std::int64_t>(opponents_.size());
    candidate_games_ = 2 * def.pairs_per_candidate * m;
    reeval_pairs_ = def.reeval_pairs > 0 ? def.reeval_pairs : def.pairs_per_candidate;
    reeval_games_ = 2 * reeval_pairs_ * m;
  }

  const TuneSpace& space() const { return ts_; }
  const std::vector<EntrantPtr>& opponents() const { return opponents_; }
  nlohmann::ordered_json Header() const { return TuneRunJson(def_, ts_, opponents_); }
  std::int64_t TotalGames() const {
    const std::int64_t m = static_cast<std::int64_t>(opponents_.size());
    return def_.budget_games + def_.validation_pairs * 2 * (2 * m + 1);
  }

  TuneResult Run(GameRun* run, Progress* progress);

 private:
  std::unique_ptr<Optimizer> MakeTheOptimizer() const;
  std::vector<ObjectiveEstimate> EvaluateBatch(const std::vector<Candidate>& batch,
                                               std::uint64_t seeds, std::int64_t pairs);
  // One generation: ask, evaluate, tell, re-evaluate; false when the budget is spent.
  bool Generation(Optimizer* opt, std::int64_t gen, std::int64_t* used);
  void Trace(const char* kind, std::int64_t generation, const Candidate& c,
             const ObjectiveEstimate& est);
  nlohmann::ordered_json Summary(const TuneResult& r, const Optimizer& opt,
                                 std::int64_t used) const;

  const TuneDef& def_;
  TuneObjective objective_;
  TuneSpace ts_;
  std::vector<EntrantPtr> opponents_;
  std::vector<double> weights_;
  EntrantPtr start_;
  std::int64_t candidate_games_ = 0, reeval_pairs_ = 0, reeval_games_ = 0;
  std::unique_ptr<GamePlayer> player_;
  Progress* progress_ = nullptr;
  std::vector<TraceEntry> trace_;
  std::vector<ConvergencePoint> convergence_;
};

std::unique_ptr<Optimizer> TuneLoop::MakeTheOptimizer() const {
  OptimizerOptions oo;
  oo.dimension = static_cast<int>(ts_.space.size());
  if (def_.budget_games < 2 * candidate_games_) {
    // Else the optimizer would say "population size must be >= 2", which names neither
    // the budget nor what it must be.
    throw std::invalid_argument(fmt::format(
        "budget_games: {} games do not pay for the two candidates a search needs at the "
        "least ({} games each: {} pairs x 2 games x {} opponent(s)); give at least {}, or "
        "lower pairs_per_candidate",
        def_.budget_games, candidate_games_, def_.pairs_per_candidate, opponents_.size(),
        2 * candidate_games_));
  }
  oo.budget = std::max<std::int64_t>(1, def_.budget_games / candidate_games_);
  oo.seed = SeedFor(def_.seed, 0x0F7ull);
  oo.initial = ts_.space.Encode(ts_.start);
  oo.step = def_.step;
  oo.population = def_.population;
  oo.algorithm_options = def_.algorithm_options;
  return MakeOptimizer(def_.algorithm, oo);
}

void TuneLoop::Trace(const char* kind, std::int64_t generation, const Candidate& c,
                     const ObjectiveEstimate& est) {
  TraceEntry t;
  t.eval = static_cast<std::int64_t>(trace_.size());
  t.kind = kind;
  t.generation = generation;
  t.candidate = c.id;
  t.subject = "candidate";
  t.against = "weighted";
  t.params = ts_.space.Decode(c.x);
  t.estimate = est;
  trace_.push_back(t);
}

// Every candidate of the batch on the same seed set, all of them as one job list; with
// racing, in rounds (one job list each: a round's games decide who plays the next), the
// clearly worse ones stop early.
std::vector<ObjectiveEstimate> TuneLoop::EvaluateBatch(const std::vector<Candidate>& batch,
                                                       std::uint64_t seeds,
                                                       std::int64_t pairs) {
  std::vector<EntrantPtr> subjects;
  for (const Candidate& c : batch) subjects.push_back(MakeEntrant(ts_.DefFor(ts_.space.Decode(c.x))));
  std::vector<PairTable> tables(batch.size());
  std::vector<bool> alive(batch.size(), true);
  const std::int64_t round = def_.racing ? def_.race_round_pairs : pairs;
  for (std::int64_t first = 0; first < pairs; first += round) {
    const std::int64_t n = std::min(round, pairs - first);
    std::vector<EntrantPtr> playing;
    for (std::size_t c = 0; c < batch.size(); ++c) {
      if (alive[c]) playing.push_back(subjects[c]);
    }
    const std::vector<PairTable> played =
        player_->PlayEach(playing, opponents_, seeds, first, n);
    for (std::size_t c = 0, s = 0; c < batch.size(); ++c) {
      if (alive[c]) AppendPairs(&tables[c], played[s++]);
    }
    if (!def_.racing || first + n >= pairs) continue;
    // Race on the pairs played so far (values minimized, as the optimizer sees them).
    std::vector<RunningStats> st(batch.size());
    std::size_t leader = batch.size();
    for (std::size_t c = 0; c < batch.size(); ++c) {
      if (!alive[c]) continue;
      st[c].Add(ToEvaluation(EstimateObjective(objective_, tables[c], weights_)));
      if (leader == batch.size() || st[c].mean < st[leader].mean) leader = c;
    }
    for (std::size_t c = 0; c < batch.size(); ++c) {
      if (alive[c] && c != leader && ClearlyWorse(st[c], st[leader], def_.race_z))
        alive[c] = false;
    }
  }
  std::vector<ObjectiveEstimate> out;
  for (const PairTable& t : tables) out.push_back(EstimateObjective(objective_, t, weights_));
  return out;
}

bool TuneLoop::Generation(Optimizer* opt, std::int64_t gen, std::int64_t* used) {
  const std::vector<Candidate> batch = opt->Ask();
  if (batch.empty()) return false;
  const std::int64_t cost =
      static_cast<std::int64_t>(batch.size()) * candidate_games_ + 2 * reeval_games_;
  if (*used + cost > def_.budget_games) {
    if (gen == 0) {
      throw std::invalid_argument(fmt::format(
          "budget_games: {} games cannot pay for one generation ({} candidates x {} games "
          "+ re-evaluation {} = {} games); raise the budget or lower pairs_per_candidate",
          def_.budget_games, batch.size(), candidate_games_, 2 * reeval_games_, cost));
    }
    return false;
  }
  const std::int64_t before = player_->next_job();
  const std::vector<ObjectiveEstimate> est =
      EvaluateBatch(batch, SearchSeedSet(def_.seed, gen), def_.pairs_per_candidate);
  std::vector<Evaluation> evals;
  double batch_best = -kInf;
  for (std::size_t c = 0; c < batch.size(); ++c) {
    evals.push_back(ToEvaluation(est[c]));
    Trace("search", gen, batch[c], est[c]);
    batch_best = std::max(batch_best, est[c].value);
  }
  opt->Tell(batch, evals);

  // Noise: the incumbent and the current leader again, on fresh common seeds.
  std::vector<Candidate> again{opt->Incumbent()};
  for (const Candidate& c : opt->Leaders(1)) {
    if (c.id != again[0].id) again.push_back(c);
  }
  const std::vector<ObjectiveEstimate> re =
      EvaluateBatch(again, ReevalSeedSet(def_.seed, gen), reeval_pairs_);
  for (std::size_t c = 0; c < again.size(); ++c) {
    opt->Tell({again[c]}, {ToEvaluation(re[c])});
    Trace("reeval", gen, again[c], re[c]);
  }
  *used += player_->next_job() - before;

  ConvergencePoint cp;
  cp.generation = gen;
  cp.games = *used;
  cp.batch_best = batch_best;
  const Pooled p = PooledValue(*opt, opt->Recommendation());
  cp.recommended = p.value;
  cp.recommended_lo = p.lo;
  cp.recommended_hi = p.hi;
  convergence_.push_back(cp);
  if (progress_ != nullptr) {
    progress_->Done(0, fmt::format("gen {} best {} {:.3f}", gen, def_.objective, cp.recommended));
  }
  return true;
}

nlohmann::ordered_json TuneLoop::Summary(const TuneResult& r, const Optimizer& opt,
                                         std::int64_t used) const {
  nlohmann::ordered_json s;
  s["type"] = "pitchlab_tune";
  s["run"] = Header();
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [name, v] : r.best) params[name] = v;
  s["best"] = {{"params", params},
               {"spec", r.best_spec},
               {"value", JsonNumber(r.best_value)},
               {"ci95", {JsonNumber(r.best_lo), JsonNumber(r.best_hi)}},
               {"games", r.best_games},
               {"note",
                "pooled over every evaluation of the optimizer's recommendation "
                "(search and re-evaluation); validation.json holds the unbiased "
                "fresh-seed numbers"}};
  s["start"] = {{"spec", r.start_spec}};
  s["search"] = {{"generations", static_cast<std::int64_t>(convergence_.size())},
                 {"evaluations", r.evaluations},
                 {"candidates", opt.asked()},
                 {"games", used}};
  s["validation"] = r.validation;
  s["games_total"] = player_->next_job();
  return s;
}

TuneResult TuneLoop::Run(GameRun* run, Progress* progress) {
  progress_ = progress;
  player_ = std::make_unique<GamePlayer>(run, std::make_shared<const MatchConfig>(def_.match));
  std::unique_ptr<Optimizer> opt = MakeTheOptimizer();
  std::int64_t used = 0;
  for (std::int64_t gen = 0; !opt->Done() && Generation(opt.get(), gen, &used); ++gen) {
  }

  TuneResult r;
  const std::vector<double> best_x = opt->Recommendation();
  const std::vector<double> best = ts_.space.Decode(best_x);
  for (std::size_t i = 0; i < best.size(); ++i) r.best.emplace_back(ts_.specs[i]->name, best[i]);
  const EntrantPtr best_entrant = MakeEntrant(ts_.DefFor(best));
  r.best_spec = best_entrant->spec;
  r.start_spec = start_->spec;
  const Pooled p = PooledValue(*opt, best_x);
  r.best_value = p.value;
  r.best_lo = p.lo;
  r.best_hi = p.hi;
  r.best_games = p.samples * 2 * static_cast<std::int64_t>(opponents_.size());
  r.evaluations = static_cast<std::int64_t>(trace_.size());

  if (def_.validation_pairs > 0) {
    ValidationPlan plan;
    plan.best = best_entrant;
    plan.start = start_;
    plan.defaults = MakeEntrant(ts_.defaults);
    plan.best_params = best;
    plan.start_params = ts_.start;
    plan.opponents = opponents_;
    plan.weights = weights_;
    plan.objective = objective_;
    plan.pairs = def_.validation_pairs;
    plan.run_seed = def_.seed;
    plan.sprt = {def_.sprt_elo0, def_.sprt_elo1, def_.sprt_alpha, def_.sprt_beta};
    r.validation = RunValidation(plan, player_.get(), &trace_);
  }
  r.games_played = player_->played();
  r.games_resumed = player_->resumed();
  r.summary = Summary(r, *opt, used);

  const std::vector<std::string> names = ts_.Names();
  r.files = {{"trace.jsonl", TraceJsonl(trace_, names)},
             {"trace.csv", TraceCsv(trace_, names)},
             {"best.toml", FormatParamsToml(ts_.ValuesFor(best))},
             {"validation.json", r.validation.dump(2) + "\n"},
             {"convergence.svg", ConvergenceSvg(convergence_, ts_.strategy, def_.objective)}};
  return r;
}

}  // namespace

nlohmann::ordered_json TuneRunJson(const TuneDef& def) {
  CheckTuneDef(def);
  return TuneLoop(def).Header();
}

TuneResult RunTune(const TuneDef& def) {
  CheckTuneDef(def);
  TuneLoop loop(def);
  Progress progress("tune " + loop.space().strategy, loop.TotalGames(), def.progress);
  GameRunOptions options;
  options.out_dir = def.out_dir;
  options.threads = def.threads;
  // A larger budget extends a finished run: the search games both budgets play are kept
  // (game_run.h), and from the first game that differs (the smaller run's validation,
  // or an algorithm whose schedule depends on its budget) the run plays on.
  options.growable = {"budget_games"};
  GameRun run(loop.Header(), options);
  run.ShowProgress(&progress);
  TuneResult r = loop.Run(&run, &progress);
  progress.Finish();
  return r;
}

}  // namespace pitchlab
