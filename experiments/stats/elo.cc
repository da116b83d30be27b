#include "experiments/stats/elo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "experiments/stats/distributions.h"

namespace pitchlab::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Nelo(double score, double sigma_per_game) {
  if (sigma_per_game > 0.0) return (score - 0.5) / sigma_per_game * kNeloPerT;
  // Zero variance: every sample scored the same. The t-value is 0 at 0.5 and unbounded
  // otherwise.
  if (score == 0.5) return 0.0;
  return score > 0.5 ? kInf : -kInf;
}

}  // namespace

double ScoreToElo(double score) {
  if (!(score >= 0.0 && score <= 1.0)) {
    throw std::invalid_argument("ScoreToElo: score = " + std::to_string(score) +
                                " is outside [0, 1]");
  }
  if (score == 0.0) return -kInf;
  if (score == 1.0) return kInf;
  // `+ 0.0` turns the -0.0 of score 0.5 into +0.0 (so it prints as 0).
  return -400.0 * std::log10(1.0 / score - 1.0) + 0.0;
}

double EloToScore(double elo) {
  if (std::isnan(elo)) throw std::invalid_argument("EloToScore: elo is NaN");
  return 1.0 / (1.0 + std::pow(10.0, -elo / 400.0));
}

double UnseenShareBound95(std::int64_t samples) {
  if (samples < 1) {
    throw std::invalid_argument("UnseenShareBound95: samples = " +
                                std::to_string(samples) + "; need at least one");
  }
  return 1.0 - std::pow(0.025, 1.0 / static_cast<double>(samples));
}

Interval ZeroSpreadScoreInterval(double score, std::int64_t samples) {
  const double q = UnseenShareBound95(samples);
  return {score * (1.0 - q), score + (1.0 - score) * q};
}

EloSummary SummarizeScore(double score, double sample_variance, std::int64_t samples,
                          int games_per_sample, double per_game_variance_factor) {
  if (!(score >= 0.0 && score <= 1.0)) {
    throw std::invalid_argument("SummarizeScore: score = " + std::to_string(score) +
                                " is outside [0, 1]");
  }
  if (!(sample_variance >= 0.0) || std::isinf(sample_variance)) {
    throw std::invalid_argument(
        "SummarizeScore: sample_variance = " + std::to_string(sample_variance) +
        " is invalid; it must be finite and >= 0");
  }
  if (samples < 1) {
    throw std::invalid_argument("SummarizeScore: samples = " + std::to_string(samples) +
                                "; need at least one sample");
  }
  if (games_per_sample < 1 || !(per_game_variance_factor > 0.0)) {
    throw std::invalid_argument(
        "SummarizeScore: games_per_sample and per_game_variance_factor must be > 0");
  }
  EloSummary out;
  out.samples = samples;
  out.games = samples * games_per_sample;
  out.score = score;
  out.sample_variance = sample_variance;
  out.score_stderr = std::sqrt(sample_variance / static_cast<double>(samples));
  if (sample_variance == 0.0) {
    out.score_ci95 = ZeroSpreadScoreInterval(score, samples);
  } else {
    const double half = kZ95 * out.score_stderr;
    out.score_ci95 = {std::max(0.0, score - half), std::min(1.0, score + half)};
  }
  out.elo = ScoreToElo(score);
  out.elo_ci95 = {ScoreToElo(out.score_ci95.lo), ScoreToElo(out.score_ci95.hi)};
  // An infinite end makes the half-width infinite (also avoids inf - inf = NaN).
  out.elo_error95 = std::isfinite(out.elo_ci95.lo) && std::isfinite(out.elo_ci95.hi)
                        ? 0.5 * (out.elo_ci95.hi - out.elo_ci95.lo)
                        : kInf;
  const double sigma_per_game = std::sqrt(per_game_variance_factor * sample_variance);
  out.nelo = Nelo(score, sigma_per_game);
  out.nelo_ci95 = {Nelo(out.score_ci95.lo, sigma_per_game),
                   Nelo(out.score_ci95.hi, sigma_per_game)};
  if (out.score_stderr > 0.0) {
    out.los = NormalCdf((score - 0.5) / out.score_stderr);
  } else {
    out.los = score > 0.5 ? 1.0 : (score < 0.5 ? 0.0 : 0.5);
  }
  return out;
}

}  // namespace pitchlab::stats
