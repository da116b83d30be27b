#include "experiments/tournament/encounter_tally.h"

#include <cmath>
#include <limits>

#include "experiments/play/game_outcome.h"
#include "experiments/stats/distributions.h"

namespace pitchlab {

void RunningMean::Add(double x) {
  ++n;
  const double d = x - mean;
  mean += d / static_cast<double>(n);
  m2 += d * (x - mean);
}

double RunningMean::SampleSd() const {
  return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : 0.0;
}

void EncounterTally::Add(const Job& job, const nlohmann::ordered_json& game) {
  // a is at home in side 0.
  const TeamOutcome a = OutcomeFor(game, job.side == 0 ? 0 : 1);
  const int a_goals = a.goals, b_goals = a.against;
  const double points = a.points;
  if (ForfeitOf(game)) ++(a.forfeited ? forfeits_a_ : forfeits_b_);
  if (points == 1.0) ++games_.wins;
  else if (points == 0.5) ++games_.draws;
  else ++games_.losses;
  if (open_pair_ == job.pair) {
    pairs_.AddPair(open_points_, points);
    goal_diff_.Add(0.5 * (open_goal_diff_ + (a_goals - b_goals)));
    open_pair_ = -1;
  } else {
    open_pair_ = job.pair;
    open_points_ = points;
    open_goal_diff_ = a_goals - b_goals;
  }
}

namespace {

nlohmann::ordered_json IntervalJson(stats::Interval i) {
  auto finite = [](double v) -> nlohmann::ordered_json {
    if (std::isfinite(v)) return v;
    return v > 0 ? "inf" : "-inf";
  };
  return {finite(i.lo), finite(i.hi)};
}

nlohmann::ordered_json Finite(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return nullptr;
  return v > 0 ? "inf" : "-inf";
}

}  // namespace

nlohmann::ordered_json EncounterJson(const std::string& a, const std::string& b,
                                     const EncounterTally& t) {
  nlohmann::ordered_json j;
  j["a"] = a;
  j["b"] = b;
  j["games"] = t.games().Games();
  j["wins"] = t.games().wins;
  j["draws"] = t.games().draws;
  j["losses"] = t.games().losses;
  j["pairs"] = t.pairs().Pairs();
  if (t.pairs().Pairs() > 0) {
    const stats::PentanomialSummary p = stats::Summarize(t.pairs());
    j["score"] = p.elo.score;
    j["score_ci95"] = IntervalJson(p.elo.score_ci95);
    j["elo"] = Finite(p.elo.elo);
    j["elo_ci95"] = IntervalJson(p.elo.elo_ci95);
    j["los"] = p.elo.los;
    j["nelo"] = Finite(p.elo.nelo);
    j["nelo_ci95"] = IntervalJson(p.elo.nelo_ci95);
  }
  const RunningMean& gd = t.goal_diff();
  j["goal_diff"] = gd.mean;
  if (gd.n >= 2) {
    const double half = stats::StudentTQuantile(0.975, static_cast<double>(gd.n - 1)) *
                        gd.SampleSd() / std::sqrt(static_cast<double>(gd.n));
    j["goal_diff_ci95"] = {gd.mean - half, gd.mean + half};
  } else {
    j["goal_diff_ci95"] = {"-inf", "inf"};
  }
  j["pentanomial"] = t.pairs().counts;
  // Only when some game was forfeited, so summaries without forfeits stay as they were.
  if (t.forfeits_a() + t.forfeits_b() > 0) {
    j["forfeits"] = {{"a", t.forfeits_a()}, {"b", t.forfeits_b()}};
  }
  if (t.games().Games() > 0) {
    const stats::TrinomialSummary tri = stats::Summarize(t.games());
    j["trinomial"] = {{"elo", Finite(tri.elo.elo)},
                      {"elo_ci95", IntervalJson(tri.elo.elo_ci95)},
                      {"los", tri.elo.los},
                      {"draw_ratio", tri.draw_ratio}};
  }
  return j;
}

}  // namespace pitchlab
