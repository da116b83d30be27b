#include "experiments/tune/tune_objective.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "base/rng.h"
#include "base/seed_streams.h"
#include "experiments/run/game_outcome.h"
#include "experiments/run/job.h"
#include "experiments/stats/elo.h"
#include "experiments/stats/intervals.h"

namespace pitchlab {

TuneObjective ParseTuneObjective(const std::string& text) {
  if (text == "score") return TuneObjective::kScore;
  if (text == "goal_diff") return TuneObjective::kGoalDiff;
  if (text == "elo") return TuneObjective::kElo;
  throw std::invalid_argument("objective: unknown objective '" + text +
                              "'; allowed: score, goal_diff, elo");
}

const char* TuneObjectiveName(TuneObjective objective) {
  switch (objective) {
    case TuneObjective::kScore:
      return "score";
    case TuneObjective::kGoalDiff:
      return "goal_diff";
    case TuneObjective::kElo:
      return "elo";
  }
  return "?";
}

std::uint64_t SearchSeedSet(std::uint64_t run_seed, std::int64_t generation) {
  return SeedFor(SeedFor(run_seed, kTuneSearchStream),
                 static_cast<std::uint64_t>(generation));
}
std::uint64_t ReevalSeedSet(std::uint64_t run_seed, std::int64_t round) {
  return SeedFor(SeedFor(run_seed, kTuneReevalStream), static_cast<std::uint64_t>(round));
}
std::uint64_t ValidationSeedSet(std::uint64_t run_seed, int which) {
  return SeedFor(SeedFor(run_seed, kTuneValidationStream),
                 static_cast<std::uint64_t>(which));
}
std::uint64_t PairSeed(std::uint64_t seed_set, std::int64_t pair, int opponent) {
  return SeedFor(seed_set, PairIndex(0, opponent + 1, pair));
}

ObjectiveEstimate EstimateObjective(TuneObjective objective, const PairTable& table,
                                    const std::vector<double>& weights) {
  if (table.empty() || table.size() != weights.size()) {
    throw std::invalid_argument(
        "objective: need one weight per opponent and at least one");
  }
  const std::size_t n = table[0].size();
  double total_weight = 0.0;
  for (std::size_t e = 0; e < table.size(); ++e) {
    if (table[e].size() != n || n == 0) {
      throw std::invalid_argument(
          "objective: every opponent needs the same number (>= 1) of pairs");
    }
    if (!(weights[e] > 0.0) || !std::isfinite(weights[e])) {
      throw std::invalid_argument("objective: weights must be positive and finite");
    }
    total_weight += weights[e];
  }
  std::vector<double> samples(n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t e = 0; e < table.size(); ++e) {
      const PairOutcome& o = table[e][p];
      const double x = objective == TuneObjective::kGoalDiff ? o.goal_diff : o.Points();
      samples[p] += weights[e] / total_weight * x;
    }
  }
  ObjectiveEstimate est;
  est.pairs = static_cast<std::int64_t>(n);
  est.games = 2 * est.pairs * static_cast<std::int64_t>(table.size());
  const double inf = std::numeric_limits<double>::infinity();
  stats::MeanSummary m;
  if (n >= 2) {
    m = stats::SummarizeMean(samples, TuneObjectiveName(objective));
  } else {
    m.n = 1;
    m.mean = samples[0];
    m.standard_error = inf;
    m.ci95 = {-inf, inf};
  }
  const double se = std::isfinite(m.standard_error) ? m.standard_error : 0.0;
  if (objective != TuneObjective::kElo) {
    est.value = m.mean;
    est.lo = m.ci95.lo;
    est.hi = m.ci95.hi;
    est.std_error = se;
    return est;
  }
  const double g = 2.0 * static_cast<double>(n);
  const auto shrink = [g](double s) {
    return (std::clamp(s, 0.0, 1.0) * g + 0.5) / (g + 1.0);
  };
  const double s = shrink(m.mean);
  est.value = stats::ScoreToElo(s);
  est.lo = n >= 2 ? stats::ScoreToElo(shrink(m.ci95.lo)) : -inf;
  est.hi = n >= 2 ? stats::ScoreToElo(shrink(m.ci95.hi)) : inf;
  // d Elo / d s = 400 / (ln 10 * s (1 - s)); the shrink scales the score by G / (G + 1).
  est.std_error = se * g / (g + 1.0) * 400.0 / (std::log(10.0) * s * (1.0 - s));
  return est;
}

PairTable GamePlayer::Play(const EntrantPtr& subject,
                           const std::vector<EntrantPtr>& opponents,
                           std::uint64_t seed_set, std::int64_t first_pair,
                           std::int64_t pairs) {
  return PlayEach({subject}, opponents, seed_set, first_pair, pairs)[0];
}

std::vector<PairTable> GamePlayer::PlayEach(const std::vector<EntrantPtr>& subjects,
                                            const std::vector<EntrantPtr>& opponents,
                                            std::uint64_t seed_set,
                                            std::int64_t first_pair, std::int64_t pairs,
                                            const std::vector<int>& indices) {
  const int m = static_cast<int>(opponents.size());
  if (m < 1 || pairs < 1 || first_pair < 0) {
    throw std::invalid_argument("tune: Play needs an opponent and pairs >= 1");
  }
  if (!indices.empty() && indices.size() != opponents.size()) {
    throw std::invalid_argument("tune: Play needs one opponent index per opponent");
  }
  // Entrant i + 1 is the opponent of index i; the encounters are (0, index + 1) in the
  // opponents' order. With the plain indices 0..M-1 this is Gauntlet(M + 1, 1).
  std::vector<EncounterDef> encounters;
  int last = -1;
  for (int e = 0; e < m; ++e) {
    const int i = indices.empty() ? e : indices[static_cast<std::size_t>(e)];
    if (i <= last) throw std::invalid_argument("tune: opponent indices must increase");
    encounters.push_back({0, i + 1, nullptr});
    last = i;
  }
  // Each subject's gauntlet, as it alone would play it: its games are jobs
  // [2 m first_pair, 2 m (first_pair + pairs)) of its schedule.
  std::vector<Schedule> schedules;
  schedules.reserve(subjects.size());
  std::vector<GameRun::Part> parts;
  for (const EntrantPtr& subject : subjects) {
    // Places of indices no opponent has now (dropped champions) are never played: they
    // hold the subject, only to keep the vector dense.
    std::vector<EntrantPtr> entrants(static_cast<std::size_t>(last + 2), subject);
    for (int e = 0; e < m; ++e) {
      entrants[static_cast<std::size_t>(encounters[static_cast<std::size_t>(e)].b)] =
          opponents[static_cast<std::size_t>(e)];
    }
    schedules.emplace_back(entrants, encounters, first_pair + pairs, seed_set, match_);
    parts.push_back({&schedules.back(), 2 * m * first_pair, schedules.back().size()});
  }
  std::vector<PairTable> tables(
      subjects.size(),
      PairTable(m, std::vector<PairOutcome>(static_cast<std::size_t>(pairs))));
  const std::int64_t per_subject = 2 * m * pairs;
  std::int64_t seen = 0;  // games reported so far, in job order
  run_->Play(parts, [&](const Job& job, const nlohmann::ordered_json& game) {
    PairTable& table = tables[static_cast<std::size_t>(seen++ / per_subject)];
    // The subject is entrant a: at home in side 0. A forfeit is a loss.
    const TeamOutcome own = OutcomeFor(game, job.side == 0 ? 0 : 1);
    PairOutcome& o =
        table[job.encounter][static_cast<std::size_t>(job.pair - first_pair)];
    (job.side == 0 ? o.first_points : o.second_points) = own.points;
    o.goal_diff += 0.5 * (own.goals - own.against);
    seeds_.push_back(job.seed);
    return true;
  });
  return tables;
}

}  // namespace pitchlab
