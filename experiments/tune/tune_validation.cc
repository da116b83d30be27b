#include "experiments/tune/tune_validation.h"

#include <limits>

#include "experiments/stats/intervals.h"
#include "experiments/stats/pentanomial.h"

namespace pitchlab {
namespace {

nlohmann::ordered_json EstimateJson(const ObjectiveEstimate& e) {
  return {{"value", JsonNumber(e.value)},
          {"ci95", {JsonNumber(e.lo), JsonNumber(e.hi)}},
          {"games", e.games}};
}

// Per pair: the weighted (over `opponents`, given as indices) per-game metric of
// best minus start; its mean with a 95% interval.
nlohmann::ordered_json Difference(const ValidationPlan& plan, const PairTable& best,
                                  const PairTable& start,
                                  const std::vector<int>& opponents) {
  double total = 0.0;
  for (int e : opponents) total += plan.weights[e];
  std::vector<double> d(static_cast<std::size_t>(plan.pairs), 0.0);
  for (std::size_t p = 0; p < d.size(); ++p) {
    for (int e : opponents) {
      const auto metric = [&](const PairOutcome& o) {
        return plan.objective == TuneObjective::kGoalDiff ? o.goal_diff : o.Points();
      };
      d[p] += plan.weights[e] / total * (metric(best[e][p]) - metric(start[e][p]));
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  stats::MeanSummary m;
  if (d.size() >= 2) {
    m = stats::SummarizeMean(d, "difference");
  } else {
    m.mean = d[0];
    m.ci95 = {-inf, inf};
  }
  return {{"metric", plan.objective == TuneObjective::kGoalDiff ? "goal_diff per game"
                                                                : "points per game"},
          {"mean", JsonNumber(m.mean)},
          {"ci95", {JsonNumber(m.ci95.lo), JsonNumber(m.ci95.hi)}},
          {"improved", m.ci95.lo > 0.0}};
}

void AddTrace(std::vector<TraceEntry>* trace, const std::string& subject,
              const std::string& against, const std::vector<double>& params,
              const ObjectiveEstimate& est) {
  TraceEntry t;
  t.eval = static_cast<std::int64_t>(trace->size());
  t.kind = "validation";
  t.generation = -1;
  t.subject = subject;
  t.against = against;
  t.params = params;
  t.estimate = est;
  trace->push_back(t);
}

}  // namespace

nlohmann::ordered_json RunValidation(const ValidationPlan& plan, GamePlayer* player,
                                     std::vector<TraceEntry>* trace) {
  const std::uint64_t seeds = ValidationSeedSet(plan.run_seed, 0);
  // The best and the start on the same fresh seeds, as one job list.
  const std::vector<PairTable> tables = player->PlayEach(
      {plan.best, plan.start}, plan.opponents, seeds, 0, plan.pairs, plan.indices);
  const bool hall = plan.pool > 0;
  const std::size_t pool = hall ? plan.pool : plan.opponents.size();
  const PairTable& best = tables[0];
  const PairTable& start = tables[1];

  nlohmann::ordered_json out;
  out["pairs"] = plan.pairs;
  out["objective"] = TuneObjectiveName(plan.objective);
  out["best"] = plan.best->spec;
  out["start"] = plan.start->spec;
  out["defaults"] = plan.defaults->spec;
  out["against"] = nlohmann::ordered_json::array();
  std::vector<int> all;  // the fixed opponents: the weighted yardstick
  for (std::size_t e = 0; e < plan.opponents.size(); ++e) {
    const int ei = static_cast<int>(e);
    if (e < pool) all.push_back(ei);
    const ObjectiveEstimate b = EstimateObjective(plan.objective, {best[e]}, {1.0});
    const ObjectiveEstimate s = EstimateObjective(plan.objective, {start[e]}, {1.0});
    AddTrace(trace, "best", plan.opponents[e]->spec, plan.best_params, b);
    AddTrace(trace, "start", plan.opponents[e]->spec, plan.start_params, s);
    nlohmann::ordered_json row = {{"opponent", plan.opponents[e]->spec},
                                  {"weight", plan.weights[e]}};
    if (hall) {
      row["champion"] = e >= pool;
      row["opponent_index"] = plan.indices.empty() ? ei : plan.indices[e];
    }
    row["best"] = EstimateJson(b);
    row["start"] = EstimateJson(s);
    row["difference"] = Difference(plan, best, start, {ei});
    out["against"].push_back(row);
  }
  const PairTable pool_best(best.begin(),
                            best.begin() + static_cast<std::ptrdiff_t>(pool));
  const PairTable pool_start(start.begin(),
                             start.begin() + static_cast<std::ptrdiff_t>(pool));
  const std::vector<double> pool_weights(
      plan.weights.begin(), plan.weights.begin() + static_cast<std::ptrdiff_t>(pool));
  const ObjectiveEstimate wb = EstimateObjective(plan.objective, pool_best, pool_weights);
  const ObjectiveEstimate ws =
      EstimateObjective(plan.objective, pool_start, pool_weights);
  out["weighted"] = {{"best", EstimateJson(wb)},
                     {"start", EstimateJson(ws)},
                     {"difference", Difference(plan, best, start, all)}};

  // Head to head: the best against the strategy's own defaults.
  const PairTable h2h = player->Play(plan.best, {plan.defaults},
                                     ValidationSeedSet(plan.run_seed, 1), 0, plan.pairs);
  stats::Pentanomial penta;
  for (const PairOutcome& o : h2h[0]) penta.AddPair(o.first_points, o.second_points);
  const stats::PentanomialSummary ps = stats::Summarize(penta);
  const stats::Sprt sprt(plan.sprt);
  const stats::SprtResult sr = sprt.Evaluate(penta);
  AddTrace(trace, "best", plan.defaults->spec, plan.best_params,
           EstimateObjective(plan.objective, h2h, {1.0}));
  nlohmann::ordered_json counts = nlohmann::ordered_json::array();
  for (std::int64_t c : penta.counts) counts.push_back(c);
  out["head_to_head"] = {
      {"opponent", plan.defaults->spec},
      {"pairs", plan.pairs},
      {"pentanomial", counts},
      {"score", JsonNumber(ps.elo.score)},
      {"score_ci95",
       {JsonNumber(ps.elo.score_ci95.lo), JsonNumber(ps.elo.score_ci95.hi)}},
      {"elo", JsonNumber(ps.elo.elo)},
      {"elo_ci95", {JsonNumber(ps.elo.elo_ci95.lo), JsonNumber(ps.elo.elo_ci95.hi)}},
      {"los", JsonNumber(ps.elo.los)},
      {"sprt",
       {{"elo0", plan.sprt.elo0},
        {"elo1", plan.sprt.elo1},
        {"alpha", plan.sprt.alpha},
        {"beta", plan.sprt.beta},
        {"llr", JsonNumber(sr.llr)},
        {"lower_bound", JsonNumber(sr.lower_bound)},
        {"upper_bound", JsonNumber(sr.upper_bound)},
        {"status", stats::DecisionName(sr.status)}}}};
  return out;
}

}  // namespace pitchlab
