#include "experiments/tournament/encounter_tally.h"

#include <cmath>
#include <limits>

#include "base/json_number.h"
#include "experiments/run/game_outcome.h"
#include "experiments/stats/distributions.h"
#include "experiments/stats/elo.h"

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
  if (points == 1.0)
    ++games_.wins;
  else if (points == 0.5)
    ++games_.draws;
  else
    ++games_.losses;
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

// Non-finite numbers are null in JSON (base/json_number.h); an interval from one
// pair (no variance to speak of) is [null, null]: unbounded.
nlohmann::ordered_json IntervalJson(stats::Interval i, bool known = true) {
  if (!known) return {nullptr, nullptr};
  return {JsonNumber(i.lo), JsonNumber(i.hi)};
}

// A perfect (or null) score has no finite Elo: what the games do show is a one-sided
// bound, from the exact (Clopper-Pearson) 95% bound on the score of n games all won
// (lost): score >= 0.05^(1/n).
nlohmann::ordered_json EloBoundJson(const stats::Trinomial& g) {
  const std::int64_t n = g.Games();
  if (n == 0 || (g.wins != n && g.losses != n)) return nullptr;
  const double elo = stats::ScoreToElo(std::pow(0.05, 1.0 / static_cast<double>(n)));
  return {{"side", g.wins == n ? ">=" : "<="},
          {"elo", g.wins == n ? elo : -elo},
          {"level", 0.95},
          {"method", "one-sided exact bound on the score of games all won (lost)"}};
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
    const bool spread = t.pairs().Pairs() >= 2;
    j["score_ci95"] = IntervalJson(p.elo.score_ci95, spread);
    j["elo"] = JsonNumber(p.elo.elo);
    j["elo_ci95"] = IntervalJson(p.elo.elo_ci95, spread);
    if (const nlohmann::ordered_json b = EloBoundJson(t.games()); !b.is_null()) {
      j["elo_bound"] = b;
    }
    j["los"] = JsonNumber(p.elo.los);
    j["nelo"] = JsonNumber(p.elo.nelo);
    j["nelo_ci95"] = IntervalJson(p.elo.nelo_ci95, spread);
  }
  const RunningMean& gd = t.goal_diff();
  j["goal_diff"] = gd.mean;
  if (gd.n >= 2) {
    const double half = stats::StudentTQuantile(0.975, static_cast<double>(gd.n - 1)) *
                        gd.SampleSd() / std::sqrt(static_cast<double>(gd.n));
    j["goal_diff_ci95"] = {gd.mean - half, gd.mean + half};
  } else {
    j["goal_diff_ci95"] = {nullptr, nullptr};  // unbounded
  }
  j["pentanomial"] = t.pairs().counts;
  // Only when some game was forfeited, so summaries without forfeits stay as they were.
  if (t.forfeits_a() + t.forfeits_b() > 0) {
    j["forfeits"] = {{"a", t.forfeits_a()}, {"b", t.forfeits_b()}};
  }
  if (t.games().Games() > 0) {
    const stats::TrinomialSummary tri = stats::Summarize(t.games());
    j["trinomial"] = {{"elo", JsonNumber(tri.elo.elo)},
                      {"elo_ci95", IntervalJson(tri.elo.elo_ci95)},
                      {"los", JsonNumber(tri.elo.los)},
                      {"draw_ratio", tri.draw_ratio}};
  }
  return j;
}

}  // namespace pitchlab
