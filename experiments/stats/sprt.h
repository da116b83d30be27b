// The sequential probability ratio test as fishtest runs it
// (server/fishtest/stats/stat_util.py: SPRT and update_SPRT).
//
// H0: elo = elo0, H1: elo = elo1 (elo0 < elo1), in the chosen EloModel. alpha is the
// false-positive rate (accepting H1 when elo = elo0), beta the false-negative rate
// (accepting H0 when elo = elo1). Wald's bounds: lower = ln(beta / (1 - alpha)),
// upper = ln((1 - beta) / alpha). After each batch the generalized LLR (llr.h) is
// compared with them: LLR < lower accepts H0 (fishtest: "rejected"), LLR > upper accepts
// H1 ("accepted"), otherwise the test goes on.
//
// Sprt is the stateless check. SprtTracker adds fishtest's dynamic overshoot correction
// (Siegmund, Sequential Analysis, Corollary 8.33): the LLR jumps past a bound by a
// random amount, which makes the realised error rates smaller than alpha and beta; the
// tracker estimates the expected overshoot from the record of new LLR minima / maxima and
// moves each bound inwards by it. It needs every update, in order, one batch apart.
#pragma once

#include <cstdint>

#include "experiments/stats/llr.h"
#include "experiments/stats/pentanomial.h"
#include "experiments/stats/trinomial.h"

namespace pitchlab::stats {

struct SprtConfig {
  double elo0 = 0.0;    // H0 (in `model` units)
  double elo1 = 5.0;    // H1; must be > elo0
  double alpha = 0.05;  // in (0, 1); alpha + beta < 1
  double beta = 0.05;   // in (0, 1)
  EloModel model = EloModel::kLogistic;
};

// Throws std::invalid_argument naming the field: elo0 / elo1 not finite or elo0 >= elo1,
// alpha or beta outside (0, 1), alpha + beta >= 1 (the bounds would cross).
void ValidateSprtConfig(const SprtConfig& config);

enum class SprtStatus { kContinue, kAcceptH0, kAcceptH1 };

// "continue", "H0" or "H1".
const char* ToString(SprtStatus status);
// What a finished test reports, in text and JSON alike: "undecided" (kContinue: the
// most pairs were played without a decision), "H0" or "H1".
const char* DecisionName(SprtStatus status);

struct SprtResult {
  double llr = 0.0;
  double lower_bound = 0.0;  // the bounds the decision used (overshoot-corrected for
  double upper_bound = 0.0;  // SprtTracker, Wald's for Sprt)
  SprtStatus status = SprtStatus::kContinue;
};

class Sprt {
 public:
  // Validates `config` (ValidateSprtConfig).
  explicit Sprt(const SprtConfig& config);

  const SprtConfig& config() const { return config_; }
  double lower_bound() const { return lower_; }  // ln(beta / (1 - alpha))
  double upper_bound() const { return upper_; }  // ln((1 - beta) / alpha)

  double Llr(const Pentanomial& pairs) const;
  double Llr(const Trinomial& games) const;
  // The decision for an LLR against Wald's bounds (strict inequalities, as fishtest).
  SprtStatus Decide(double llr) const;
  SprtResult Evaluate(const Pentanomial& pairs) const;
  SprtResult Evaluate(const Trinomial& games) const;

 private:
  SprtConfig config_;
  double lower_;
  double upper_;
};

class SprtTracker {
 public:
  // batch_size: samples (pairs or games) between updates; fishtest uses the worker
  // batch, a local run can update after every pair (1).
  explicit SprtTracker(const SprtConfig& config, std::int64_t batch_size = 1);

  // Feeds the cumulative results after a batch and returns the decision with the
  // overshoot-corrected bounds.
  SprtResult Update(const Pentanomial& cumulative_pairs);
  SprtResult Update(const Trinomial& cumulative_games);
  // The bookkeeping step itself: `samples` is the cumulative sample count the LLR was
  // computed from. If samples is not a multiple of the batch size, goes backwards, or a
  // batch was skipped, the correction is reset or dropped exactly as fishtest does.
  SprtResult Update(std::int64_t samples, double llr);

  const Sprt& sprt() const { return sprt_; }
  // Whether the overshoot correction is still in force (fishtest deletes it when its
  // contract is violated: a sample count off the batch grid or one that went down).
  bool overshoot_valid() const { return valid_; }

 private:
  Sprt sprt_;
  std::int64_t batch_size_;
  bool valid_ = true;
  std::int64_t last_update_ = 0;
  // Running record of new lows (ref0) and highs (ref1) of the LLR and the sums of the
  // jumps past them (m) and of their squares (sq).
  double ref0_ = 0.0, m0_ = 0.0, sq0_ = 0.0;
  double ref1_ = 0.0, m1_ = 0.0, sq1_ = 0.0;
};

}  // namespace pitchlab::stats
