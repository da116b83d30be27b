// Elo arithmetic shared by the trinomial (per game) and pentanomial (per pair) estimates.
//
// Conventions used throughout experiments/stats:
// - Everything is from player A's side. A game scores 1 (win), 0.5 (draw) or 0 (loss).
// - "score" is A's mean points per game, in [0, 1].
// - Logistic Elo: a score s corresponds to Elo = -400 * log10(1 / s - 1), so s = 0.5 is
//   0 Elo and swapping A and B negates it. s = 0 and s = 1 map to -inf and +inf: with a
//   perfect score the maximum-likelihood Elo is unbounded, and we say so rather than
//   invent a number (callers that print or serialize must handle non-finite values).
// - Normalized Elo (nElo), as fastchess and fishtest define it: the t-value of the score
//   per game, (s - 0.5) / sigma_per_game, times 800 / ln 10. Near s = 0.5 without
//   draws (sigma = 0.5) it equals logistic Elo; draws shrink sigma and raise nElo.
//   fishtest: server/fishtest/stats/LLRcalc.py, nelo_divided_by_nt = 800 / log(10) and
//   LLR_normalized_alt (sigma_pg = sqrt(var) per game, sqrt(2 var) for pentanomial pair
//   averages); fastchess: app/src/matchmaking/elo/elo_wdl.cpp and elo_pentanomial.cpp,
//   scoreToNeloDiff. nElo is comparable across draw rates and time controls; logistic Elo
//   is not.
// - 95% intervals use the normal approximation of the mean score (z = 1.95996...) and
//   are mapped to Elo by the monotone score -> Elo transform, as cutechess, fastchess
//   and fishtest's get_elo do. The score interval is clipped to [0, 1]. With few
//   samples near a perfect score this interval is too narrow; it is the convention of
//   those tools, not an exact interval.
// - Zero spread (every sample scored the same: all pairs drawn or level, all games
//   won, ...): the normal interval would have zero width ("0.50 [0.50, 0.50]" from 4
//   drawn pairs), which reads as certainty. Then the interval is exact instead: the
//   share q of samples with any other outcome, 0 of n observed, is at most
//   q+ = 1 - 0.025^(1/n) with 97.5% confidence (the Clopper-Pearson bound for zero
//   events in n trials, C. J. Clopper and E. S. Pearson, Biometrika 26 (1934) 404-413;
//   about 3.7 / n, the "rule of three" at 97.5%), and since every score lies in
//   [0, 1] the mean score lies in [v (1 - q+), v + (1 - v) q+] for the observed
//   score v: a 95% interval (2.5% each side) that is never zero-width, e.g. 4 drawn
//   pairs give 0.50 [0.20, 0.80] and 8 pairs all won 1.00 [0.63, 1.00]. Samples with
//   any spread keep the normal interval (unchanged).
#pragma once

#include <cstdint>

namespace pitchlab::stats {

// A closed interval [lo, hi]. Bounds may be infinite (see the Elo conventions above).
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// 800 / ln 10 = 347.4355855...: nElo per unit of t-value (fishtest nelo_divided_by_nt).
inline constexpr double kNeloPerT = 347.43558552260146;

// z for a two-sided 95% normal interval: NormalQuantile(0.975).
inline constexpr double kZ95 = 1.959963984540054;

// Logistic Elo of a score in [0, 1]: -400 log10(1/s - 1); 0 -> -inf, 1 -> +inf.
// Throws std::invalid_argument outside [0, 1] or for NaN.
double ScoreToElo(double score);

// Inverse of ScoreToElo: 1 / (1 + 10^(-elo / 400)). Accepts +-infinity.
double EloToScore(double elo);

// Score, Elo and nElo estimates from a set of independent samples: games for the
// trinomial model, pairs for the pentanomial one.
struct EloSummary {
  std::int64_t samples = 0;    // games (trinomial) or pairs (pentanomial)
  std::int64_t games = 0;      // games behind the estimate
  double score = 0.5;          // A's mean points per game, [0, 1]
  double sample_variance = 0;  // variance of one sample's per-game score (ML, 1/n)
  double score_stderr = 0;     // standard error of `score`: sqrt(variance / samples)
  Interval score_ci95;         // score +- z * stderr, clipped to [0, 1]; zero spread:
                               // ZeroSpreadScoreInterval (above)
  double elo = 0;              // ScoreToElo(score)
  Interval elo_ci95;           // ScoreToElo of the score interval's ends
  // Half the width of elo_ci95: the "+/-" number cutechess, fastchess and fishtest
  // print. Infinite when an end is.
  double elo_error95 = 0;
  double nelo = 0;     // normalized Elo (see above)
  Interval nelo_ci95;  // nElo of the score interval's ends
  // Likelihood of superiority, P(true score > 0.5), normal approximation
  // Phi((score - 0.5) / stderr), as fastchess prints it (EloWDL::los,
  // EloPentanomial::los) and fishtest's stat_util.get_elo computes it. With zero
  // variance it is 1, 0 or 0.5 for a score above, below or at 0.5.
  double los = 0.5;
};

// q+ = 1 - 0.025^(1/n): the 97.5% Clopper-Pearson upper bound on the share of an
// outcome seen in none of n >= 1 samples (throws std::invalid_argument for n < 1).
double UnseenShareBound95(std::int64_t samples);
// The 95% interval of a mean score when all n samples scored `score` (above):
// [score (1 - q+), score + (1 - score) q+].
Interval ZeroSpreadScoreInterval(double score, std::int64_t samples);

// Fills an EloSummary from the mean score per game, the variance of one sample's
// per-game score, the number of samples and how many games each sample holds
// (1 for a game, 2 for a pair). `per_game_variance_factor` converts the sample variance
// to a per-game variance for nElo: 1 for games, 2 for pairs (a pair's average of two
// games has half a game's variance when the games are independent).
EloSummary SummarizeScore(double score, double sample_variance, std::int64_t samples,
                          int games_per_sample, double per_game_variance_factor);

}  // namespace pitchlab::stats
