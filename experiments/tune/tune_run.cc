// RunTune: the ask/tell loop on played games (see tune.h for the whole picture).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "base/rng.h"
#include "base/seed_streams.h"
#include "experiments/run/game_run.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_def.h"
#include "experiments/tune/tune_objective.h"
#include "experiments/tune/tune_outputs.h"
#include "experiments/tune/tune_recommend.h"
#include "experiments/tune/tune_space.h"
#include "experiments/tune/tune_validation.h"
#include "optimizer/optimizer.h"
#include "optimizer/racing.h"
#include "strategies/core/params_file.h"

namespace pitchlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
Pooled PooledValue(const EvaluationArchive& archive, const std::vector<double>& x) {
  Pooled p;
  const auto id = archive.Find(x);
  if (!id) return p;
  const RunningStats& s = archive.Get(*id).stats;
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

// The opponents one evaluation plays: the fixed ones, then the champions kept now, with
// their weights and opponent indices (the seed contract, tune.h).
struct OpponentSet {
  std::vector<EntrantPtr> entrants;
  std::vector<double> weights;
  std::vector<int> indices;
  std::int64_t size() const { return static_cast<std::int64_t>(entrants.size()); }
};

// A champion of the hall of fame (tune.h).
struct Champion {
  EntrantPtr entrant;
  int index = 0;                // opponent index: M + (admission number)
  std::int64_t candidate = -1;  // the optimizer's id of its point
  std::vector<double> params;   // real units (space order)
  std::int64_t admitted = 0;    // first generation it plays
  std::int64_t dropped = -1;    // first generation it no longer plays (-1: kept)
  Pooled value;                 // its pooled value on the fixed opponents at admission
};

// Both values of an evaluation: against the generation's whole set (what the
// optimizer is told) and against the fixed opponents alone (the yardstick).
struct BatchValues {
  std::vector<ObjectiveEstimate> all, pool;
};

// One tuning run: its definition resolved once (space, opponents), the optimizer and
// the games' player, and what the loop records.
class TuneLoop {
 public:
  TuneLoop(const TuneDef& def, const RunContext& run)
      : def_(def),
        run_(run),
        objective_(ParseTuneObjective(def.objective)),
        ts_(BuildTuneSpace(def, run.base_dir)) {
    for (const TuneOpponent& o : def.opponents) {
      opponents_.push_back(MakeEntrant(o.spec, run.base_dir));
      weights_.push_back(o.weight);
    }
    start_ = MakeEntrant(ts_.DefFor(ts_.start));
    const std::int64_t m = static_cast<std::int64_t>(opponents_.size());
    candidate_games_ = 2 * run.pairs * m;
    reeval_pairs_ = def.reeval_pairs > 0 ? def.reeval_pairs : run.pairs;
    reeval_games_ = 2 * reeval_pairs_ * m;
    hall_ = def.hall_of_fame > 0;
  }

  const TuneSpace& space() const { return ts_; }
  const std::vector<EntrantPtr>& opponents() const { return opponents_; }
  nlohmann::ordered_json Header() const {
    return TuneRunJson(def_, run_, ts_, opponents_);
  }
  // The most games the run plays (progress only: a hall of fame's validation plays the
  // champions kept at the end, at most hall_of_fame).
  std::int64_t TotalGames() const {
    const std::int64_t m =
        static_cast<std::int64_t>(opponents_.size()) + def_.hall_of_fame;
    return def_.budget_games + def_.validation_pairs * 2 * (2 * m + 1);
  }

  // Makes the optimizer once (its name and options checked) and checks the budget
  // against the smallest meaningful one (tune_def.h): everything that could refuse the
  // run, before anything is written.
  void Validate() const;

  TuneResult Run(GameRun* run, Progress* progress);

 private:
  // The optimizer of the run; with `budget` > 0 (candidates) one with that budget
  // instead of the run's (Validate: a budget that cuts no batch).
  std::unique_ptr<Optimizer> MakeTheOptimizer(std::int64_t budget = 0) const;
  TuneBudgetFloor BudgetFloor(const Optimizer& opt) const {
    return MinimumTuneBudget(opt.StepCandidates(), run_.pairs, reeval_pairs_,
                             static_cast<std::int64_t>(opponents_.size()));
  }
  BatchValues EvaluateBatch(const std::vector<Candidate>& batch, const OpponentSet& set,
                            std::uint64_t seeds, std::int64_t pairs);
  // One generation: ask, evaluate, tell, re-evaluate; false when the budget is spent.
  bool Generation(Optimizer* opt, std::int64_t gen, std::int64_t* used);
  void Trace(const char* kind, std::int64_t generation, const Candidate& c,
             const ObjectiveEstimate& est, double pool_value);

  // Hall of fame (tune.h). The fixed opponents and the champions kept now.
  OpponentSet CurrentSet() const;
  // The recommendation (tune_recommend.h): with a hall of fame chosen on the fixed
  // opponents alone.
  std::vector<double> Recommended(const Optimizer& opt) const;
  Pooled RecommendedValue(const std::vector<double>& x, const Optimizer& opt) const;
  // Records a candidate's value on the fixed opponents.
  void AddPoolValue(const Candidate& c, const ObjectiveEstimate& pool);
  // The champion the recommendation makes before generation `gen`, if any (not yet
  // admitted); *considered is set to the point looked at once it has been evaluated
  // (a point not evaluated yet is looked at again).
  std::optional<Champion> NextChampion(const Optimizer& opt, std::int64_t gen,
                                       std::vector<double>* considered) const;
  // Admits `c` (the oldest kept champion leaves when the hall is full), with trace lines.
  void Admit(Champion c, std::int64_t gen);
  void TraceChampion(const char* kind, const Champion& c, std::int64_t gen);
  nlohmann::ordered_json HallOfFameJson() const;

  nlohmann::ordered_json Summary(const TuneResult& r, const Optimizer& opt,
                                 std::int64_t used) const;

  const TuneDef& def_;
  const RunContext& run_;
  TuneObjective objective_;
  TuneSpace ts_;
  std::vector<EntrantPtr> opponents_;
  std::vector<double> weights_;
  EntrantPtr start_;
  std::int64_t candidate_games_ = 0, reeval_pairs_ = 0, reeval_games_ = 0;
  bool hall_ = false;
  std::vector<Champion> champions_;  // every champion ever admitted, in index order
  std::vector<std::size_t> kept_;    // the champions kept now, oldest first
  std::vector<double> considered_;   // the recommendation looked at last (admission)
  // Hall of fame: every evaluation's value on the fixed opponents, by point, and the
  // optimizer's candidate of each entry (for re-evaluating the leader).
  EvaluationArchive pool_archive_;
  std::vector<Candidate> pool_candidates_;
  std::unique_ptr<GamePlayer> player_;
  Progress* progress_ = nullptr;
  std::vector<TraceEntry> trace_;
  std::vector<ConvergencePoint> convergence_;
};

std::unique_ptr<Optimizer> TuneLoop::MakeTheOptimizer(std::int64_t budget) const {
  OptimizerOptions oo;
  oo.dimension = static_cast<int>(ts_.space.size());
  oo.budget = budget > 0
                  ? budget
                  : std::max<std::int64_t>(1, def_.budget_games / candidate_games_);
  oo.seed = SeedFor(run_.seed, kTuneOptimizerStream);
  oo.initial = ts_.space.Encode(ts_.start);
  oo.step = def_.step;
  oo.population = def_.population;
  oo.algorithm_options = def_.algorithm_options;
  return MakeOptimizer(def_.algorithm, oo);
}

void TuneLoop::Validate() const {
  // The options are checked whatever the budget; the step (StepCandidates) does not
  // depend on it. A budget below the floor would make some algorithms fail on their own
  // terms ("population size must be >= 2"), naming neither the budget nor what it must
  // be: the probe has one that cuts no batch, and the floor says what the budget needs.
  constexpr std::int64_t kProbeCandidates = 1'000'000;
  std::unique_ptr<Optimizer> opt;
  try {
    opt = MakeTheOptimizer(
        std::max(kProbeCandidates, def_.budget_games / candidate_games_));
  } catch (const std::invalid_argument& e) {
    // Name the key: the options when some were given (OptionReader's messages list the
    // allowed keys and values), else the algorithm.
    throw std::invalid_argument(
        (def_.algorithm_options.empty() ? "algorithm: " : "algorithm_options: ") +
        std::string(e.what()));
  }
  CheckTuneBudget(def_.budget_games, BudgetFloor(*opt), def_.algorithm);
}

void TuneLoop::Trace(const char* kind, std::int64_t generation, const Candidate& c,
                     const ObjectiveEstimate& est, double pool_value) {
  TraceEntry t;
  t.eval = static_cast<std::int64_t>(trace_.size());
  t.kind = kind;
  t.generation = generation;
  t.candidate = c.id;
  t.subject = "candidate";
  t.against = "weighted";
  t.params = ts_.space.Decode(c.x);
  t.estimate = est;
  t.pool_value = pool_value;
  trace_.push_back(t);
}

OpponentSet TuneLoop::CurrentSet() const {
  OpponentSet set{opponents_, weights_, {}};
  for (std::size_t e = 0; e < opponents_.size(); ++e)
    set.indices.push_back(static_cast<int>(e));
  for (std::size_t k : kept_) {
    set.entrants.push_back(champions_[k].entrant);
    set.weights.push_back(def_.hall_of_fame_weight);
    set.indices.push_back(champions_[k].index);
  }
  return set;
}

std::vector<double> TuneLoop::Recommended(const Optimizer& opt) const {
  return TuneRecommendation(hall_ ? &pool_archive_ : nullptr, opt);
}

Pooled TuneLoop::RecommendedValue(const std::vector<double>& x,
                                  const Optimizer& opt) const {
  return PooledValue(hall_ ? pool_archive_ : opt.archive(), x);
}

void TuneLoop::AddPoolValue(const Candidate& c, const ObjectiveEstimate& pool) {
  const auto found = pool_archive_.Find(c.x);
  const std::int64_t id = found ? *found : pool_archive_.Register(c.x);
  if (!found) pool_candidates_.push_back(c);
  pool_archive_.Add(id, ToEvaluation(pool));
}

std::optional<Champion> TuneLoop::NextChampion(const Optimizer& opt, std::int64_t gen,
                                               std::vector<double>* considered) const {
  if (!hall_ || gen == 0) return std::nullopt;
  const std::vector<double> x = Recommended(opt);
  if (x == considered_) return std::nullopt;  // unchanged since the last generation
  const auto id = opt.archive().Find(x);
  // Not evaluated yet (no candidate qualifies): not remembered, so that the point is
  // considered again once it is.
  if (!id) return std::nullopt;
  *considered = x;
  const std::int64_t entrants =
      1 + static_cast<std::int64_t>(opponents_.size() + champions_.size()) + 1;
  if (entrants > kMaxScheduleEntrants) return std::nullopt;
  Champion c;
  c.params = ts_.space.Decode(x);
  c.entrant = MakeEntrant(ts_.DefFor(c.params));
  const auto same = [&](const EntrantPtr& e) {
    return e->spec == c.entrant->spec || e->def->resolved == c.entrant->def->resolved;
  };
  for (const EntrantPtr& e : opponents_) {
    if (same(e)) return std::nullopt;
  }
  for (std::size_t k : kept_) {
    if (same(champions_[k].entrant)) return std::nullopt;
  }
  c.index = static_cast<int>(opponents_.size() + champions_.size());
  c.candidate = *id;
  c.admitted = gen;
  c.value = PooledValue(pool_archive_, x);
  return c;
}

void TuneLoop::TraceChampion(const char* kind, const Champion& c, std::int64_t gen) {
  TraceEntry t;
  t.eval = static_cast<std::int64_t>(trace_.size());
  t.kind = kind;
  t.generation = gen;
  t.candidate = c.candidate;
  t.subject = "champion";
  t.against = c.entrant->spec;
  t.params = c.params;
  t.estimate.value = c.value.value;
  t.estimate.lo = c.value.lo;
  t.estimate.hi = c.value.hi;
  t.pool_value = c.value.value;
  t.opponent_index = c.index;
  trace_.push_back(t);
}

void TuneLoop::Admit(Champion c, std::int64_t gen) {
  if (static_cast<std::int64_t>(kept_.size()) >= def_.hall_of_fame) {
    Champion& oldest = champions_[kept_.front()];
    oldest.dropped = gen;
    TraceChampion("drop", oldest, gen);
    kept_.erase(kept_.begin());
  }
  champions_.push_back(std::move(c));
  kept_.push_back(champions_.size() - 1);
  TraceChampion("admit", champions_.back(), gen);
}

nlohmann::ordered_json TuneLoop::HallOfFameJson() const {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  const std::vector<std::string> names = ts_.Names();
  for (const Champion& c : champions_) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size() && i < c.params.size(); ++i)
      params[names[i]] = c.params[i];
    list.push_back(
        {{"opponent_index", c.index},
         {"spec", c.entrant->spec},
         {"params", params},
         {"candidate", c.candidate},
         {"admitted_generation", c.admitted},
         {"dropped_generation",
          c.dropped >= 0 ? nlohmann::ordered_json(c.dropped) : nlohmann::ordered_json()},
         {"kept", c.dropped < 0},
         {"value", JsonNumber(c.value.value)},
         {"ci95", {JsonNumber(c.value.lo), JsonNumber(c.value.hi)}}});
  }
  return {{"size", def_.hall_of_fame},
          {"weight", def_.hall_of_fame_weight},
          {"note",
           "champions: the recommendation, admitted before a generation when it changed "
           "and differed from every opponent; value = its pooled value against the fixed "
           "opponents at admission; opponent_index = its seed index (tune.h)"},
          {"champions", list}};
}

// Every candidate of the batch on the same seed set, all of them as one job list; with
// racing, in rounds (one job list each: a round's games decide who plays the next), the
// clearly worse ones stop early.
BatchValues TuneLoop::EvaluateBatch(const std::vector<Candidate>& batch,
                                    const OpponentSet& set, std::uint64_t seeds,
                                    std::int64_t pairs) {
  std::vector<EntrantPtr> subjects;
  for (const Candidate& c : batch)
    subjects.push_back(MakeEntrant(ts_.DefFor(ts_.space.Decode(c.x))));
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
        player_->PlayEach(playing, set.entrants, seeds, first, n, set.indices);
    for (std::size_t c = 0, s = 0; c < batch.size(); ++c) {
      if (alive[c]) AppendPairs(&tables[c], played[s++]);
    }
    if (!def_.racing || first + n >= pairs) continue;
    // Race on the pairs played so far (values minimized, as the optimizer sees them).
    std::vector<RunningStats> st(batch.size());
    std::size_t leader = batch.size();
    for (std::size_t c = 0; c < batch.size(); ++c) {
      if (!alive[c]) continue;
      st[c].Add(ToEvaluation(EstimateObjective(objective_, tables[c], set.weights)));
      if (leader == batch.size() || st[c].mean < st[leader].mean) leader = c;
    }
    for (std::size_t c = 0; c < batch.size(); ++c) {
      if (alive[c] && c != leader && ClearlyWorse(st[c], st[leader], def_.race_z))
        alive[c] = false;
    }
  }
  BatchValues out;
  const std::size_t m = opponents_.size();
  for (const PairTable& t : tables) {
    out.all.push_back(EstimateObjective(objective_, t, set.weights));
    if (!hall_) continue;
    const PairTable fixed(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(m));
    out.pool.push_back(EstimateObjective(objective_, fixed, weights_));
  }
  return out;
}

bool TuneLoop::Generation(Optimizer* opt, std::int64_t gen, std::int64_t* used) {
  const std::vector<Candidate> batch = opt->Ask();
  if (batch.empty()) return false;
  // Hall of fame: the champion this generation would admit counts in its cost.
  std::vector<double> considered = considered_;
  std::optional<Champion> next = NextChampion(*opt, gen, &considered);
  const std::int64_t m = static_cast<std::int64_t>(opponents_.size());
  const std::int64_t playing =
      m +
      std::min<std::int64_t>(def_.hall_of_fame,
                             static_cast<std::int64_t>(kept_.size()) + (next ? 1 : 0));
  const std::int64_t candidate_games = candidate_games_ / m * playing;
  const std::int64_t reeval_games = reeval_games_ / m * playing;
  const std::int64_t cost =
      static_cast<std::int64_t>(batch.size()) * candidate_games + 2 * reeval_games;
  if (*used + cost > def_.budget_games) {
    if (gen == 0) {
      // Validate() refused every budget below the floor, and the first batch is never
      // larger than a step (StepCandidates): this is a bug, not bad input.
      throw std::logic_error(fmt::format(
          "tune: the first generation ({} candidates, {} games) does not fit in a budget "
          "of {} games that passed the floor ({})",
          batch.size(), cost, def_.budget_games, BudgetFloor(*opt).Explain()));
    }
    return false;
  }
  considered_ = considered;
  if (next) Admit(std::move(*next), gen);
  const OpponentSet set = CurrentSet();
  const std::int64_t before = player_->next_job();
  const BatchValues est =
      EvaluateBatch(batch, set, SearchSeedSet(run_.seed, gen), run_.pairs);
  std::vector<Evaluation> evals;
  double batch_best = -kInf;
  for (std::size_t c = 0; c < batch.size(); ++c) {
    evals.push_back(ToEvaluation(est.all[c]));
    const double pool = hall_ ? est.pool[c].value : kNaN;
    Trace("search", gen, batch[c], est.all[c], pool);
    if (hall_) AddPoolValue(batch[c], est.pool[c]);
    // With a hall of fame the curve's points are on the fixed opponents, as the best.
    batch_best = std::max(batch_best, hall_ ? pool : est.all[c].value);
  }
  opt->Tell(batch, evals);

  // Noise: the incumbent and the current leader again, on fresh common seeds. With a
  // hall of fame the leader is the yardstick's (values on the fixed opponents).
  std::vector<Candidate> again{opt->Incumbent()};
  std::vector<Candidate> leaders = opt->Leaders(1);
  if (hall_) {
    leaders.clear();
    for (std::int64_t id : pool_archive_.TopByMean(1, 1))
      leaders.push_back(pool_candidates_[static_cast<std::size_t>(id)]);
  }
  for (const Candidate& c : leaders) {
    if (c.id != again[0].id) again.push_back(c);
  }
  const BatchValues re =
      EvaluateBatch(again, set, ReevalSeedSet(run_.seed, gen), reeval_pairs_);
  for (std::size_t c = 0; c < again.size(); ++c) {
    opt->Tell({again[c]}, {ToEvaluation(re.all[c])});
    Trace("reeval", gen, again[c], re.all[c], hall_ ? re.pool[c].value : kNaN);
    if (hall_) AddPoolValue(again[c], re.pool[c]);
  }
  *used += player_->next_job() - before;

  ConvergencePoint cp;
  cp.generation = gen;
  cp.games = *used;
  cp.batch_best = batch_best;
  const Pooled p = RecommendedValue(Recommended(*opt), *opt);
  cp.recommended = p.value;
  cp.recommended_lo = p.lo;
  cp.recommended_hi = p.hi;
  convergence_.push_back(cp);
  if (progress_ != nullptr) {
    progress_->Done(
        0, fmt::format("gen {} best {} {:.3f}", gen, def_.objective, cp.recommended));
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
  if (hall_) {
    s["best"]["note"] =
        "pooled over every evaluation of the recommendation (search and re-evaluation) "
        "against the fixed opponents only: the hall of fame changes between generations, "
        "they do not (tune.h); validation.json holds the unbiased fresh-seed numbers";
    s["hall_of_fame"] = HallOfFameJson();
  }
  s["validation"] = r.validation;
  s["games_total"] = player_->next_job();
  return s;
}

TuneResult TuneLoop::Run(GameRun* run, Progress* progress) {
  progress_ = progress;
  player_ =
      std::make_unique<GamePlayer>(run, std::make_shared<const MatchConfig>(run_.match));
  std::unique_ptr<Optimizer> opt = MakeTheOptimizer();
  std::int64_t used = 0;
  for (std::int64_t gen = 0; !opt->Done() && Generation(opt.get(), gen, &used); ++gen) {
  }

  TuneResult r;
  const std::vector<double> best_x = Recommended(*opt);
  const std::vector<double> best = ts_.space.Decode(best_x);
  for (std::size_t i = 0; i < best.size(); ++i)
    r.best.emplace_back(ts_.specs[i]->name, best[i]);
  const EntrantPtr best_entrant = MakeEntrant(ts_.DefFor(best));
  r.best_spec = best_entrant->spec;
  r.start_spec = start_->spec;
  const Pooled p = RecommendedValue(best_x, *opt);
  r.best_value = p.value;
  r.best_lo = p.lo;
  r.best_hi = p.hi;
  r.best_games = p.samples * 2 * static_cast<std::int64_t>(opponents_.size());
  r.evaluations = static_cast<std::int64_t>(std::count_if(
      trace_.begin(), trace_.end(),
      [](const TraceEntry& t) { return t.kind == "search" || t.kind == "reeval"; }));

  if (def_.validation_pairs > 0) {
    ValidationPlan plan;
    plan.best = best_entrant;
    plan.start = start_;
    plan.defaults = MakeEntrant(ts_.defaults);
    plan.best_params = best;
    plan.start_params = ts_.start;
    plan.opponents = opponents_;
    plan.weights = weights_;
    if (hall_) {
      const OpponentSet set = CurrentSet();  // the fixed opponents and the champions kept
      plan.opponents = set.entrants;
      plan.weights = set.weights;
      plan.indices = set.indices;
      plan.pool = opponents_.size();
    }
    plan.objective = objective_;
    plan.pairs = def_.validation_pairs;
    plan.run_seed = run_.seed;
    plan.sprt = {def_.sprt_elo0, def_.sprt_elo1, def_.sprt_alpha, def_.sprt_beta};
    r.validation = RunValidation(plan, player_.get(), &trace_);
  }
  r.games_played = player_->played();
  r.games_resumed = player_->resumed();
  r.summary = Summary(r, *opt, used);

  const std::vector<std::string> names = ts_.Names();
  r.files = {
      {"trace.jsonl", TraceJsonl(trace_, names, hall_)},
      {"trace.csv", TraceCsv(trace_, names, hall_)},
      {"best.toml", FormatParamsToml(ts_.ValuesFor(best))},
      {"validation.json", r.validation.dump(2) + "\n"},
      {"convergence.svg", ConvergenceSvg(convergence_, ts_.strategy, def_.objective)}};
  return r;
}

}  // namespace

void ValidateTuneDef(const TuneDef& def, const RunContext& run) {
  CheckTuneDef(def, run);
  TuneLoop(def, run).Validate();
}

nlohmann::ordered_json TuneRunJson(const TuneDef& def, const RunContext& run) {
  CheckTuneDef(def, run);
  const TuneLoop loop(def, run);
  loop.Validate();
  return loop.Header();
}

TuneResult RunTune(const TuneDef& def, const RunContext& ctx) {
  CheckTuneDef(def, ctx);
  TuneLoop loop(def, ctx);
  loop.Validate();  // before the stream's header is written
  Progress progress("tune " + loop.space().strategy, loop.TotalGames(), ctx.progress);
  // A larger budget extends a finished run: the search games both budgets play are kept
  // (game_run.h), and from the first game that differs (the smaller run's validation,
  // or an algorithm whose schedule depends on its budget) the run plays on.
  GameRun run(loop.Header(), ctx.RunnerOptions({"budget_games"}));
  run.ShowProgress(&progress);
  TuneResult r = loop.Run(&run, &progress);
  run.CheckNoGamesBeyond(run.games());  // its stream holds no game it did not ask for
  progress.Finish();
  return r;
}

StreamReplayReport ReplayTune(const TuneDef& def, const RunContext& ctx,
                              StreamReplay* replay) {
  CheckTuneDef(def, ctx);
  TuneLoop loop(def, ctx);
  loop.Validate();
  GameRunOptions options;  // no output folder: nothing written
  options.threads = 1;
  options.replay = replay;
  GameRun run(loop.Header(), options);
  try {
    loop.Run(&run, nullptr);
  } catch (const StreamReplayEnded&) {
    // The stream holds no line for a game the loop asked for: the replay says so.
  }
  return replay->Finish();
}

}  // namespace pitchlab
