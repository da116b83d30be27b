#include "experiments/stats/sprt.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pitchlab::stats {
namespace {

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("SPRT config: " + what);
}

}  // namespace

void ValidateSprtConfig(const SprtConfig& c) {
  if (!std::isfinite(c.elo0))
    Fail("elo0 = " + std::to_string(c.elo0) + "; must be finite");
  if (!std::isfinite(c.elo1))
    Fail("elo1 = " + std::to_string(c.elo1) + "; must be finite");
  if (!(c.elo0 < c.elo1)) {
    Fail("elo0 = " + std::to_string(c.elo0) +
         " must be less than elo1 = " + std::to_string(c.elo1));
  }
  if (!(c.alpha > 0.0 && c.alpha < 1.0)) {
    Fail("alpha = " + std::to_string(c.alpha) + "; allowed: (0, 1)");
  }
  if (!(c.beta > 0.0 && c.beta < 1.0)) {
    Fail("beta = " + std::to_string(c.beta) + "; allowed: (0, 1)");
  }
  if (!(c.alpha + c.beta < 1.0)) {
    Fail("alpha + beta = " + std::to_string(c.alpha + c.beta) +
         "; must be < 1 or the lower bound would not be below the upper one");
  }
}

const char* ToString(SprtStatus status) {
  switch (status) {
    case SprtStatus::kContinue:
      return "continue";
    case SprtStatus::kAcceptH0:
      return "H0";
    case SprtStatus::kAcceptH1:
      return "H1";
  }
  return "?";
}

const char* DecisionName(SprtStatus status) {
  return status == SprtStatus::kContinue ? "undecided" : ToString(status);
}

Sprt::Sprt(const SprtConfig& config) : config_(config) {
  ValidateSprtConfig(config);
  lower_ = std::log(config.beta / (1.0 - config.alpha));
  upper_ = std::log((1.0 - config.beta) / config.alpha);
}

double Sprt::Llr(const Pentanomial& pairs) const {
  return stats::Llr(config_.model, config_.elo0, config_.elo1, pairs);
}

double Sprt::Llr(const Trinomial& games) const {
  return stats::Llr(config_.model, config_.elo0, config_.elo1, games);
}

SprtStatus Sprt::Decide(double llr) const {
  if (llr < lower_) return SprtStatus::kAcceptH0;
  if (llr > upper_) return SprtStatus::kAcceptH1;
  return SprtStatus::kContinue;
}

SprtResult Sprt::Evaluate(const Pentanomial& pairs) const {
  const double llr = Llr(pairs);
  return {llr, lower_, upper_, Decide(llr)};
}

SprtResult Sprt::Evaluate(const Trinomial& games) const {
  const double llr = Llr(games);
  return {llr, lower_, upper_, Decide(llr)};
}

SprtTracker::SprtTracker(const SprtConfig& config, std::int64_t batch_size)
    : sprt_(config), batch_size_(batch_size) {
  if (batch_size < 1) {
    throw std::invalid_argument(
        "SprtTracker: batch_size = " + std::to_string(batch_size) + "; must be >= 1");
  }
}

SprtResult SprtTracker::Update(const Pentanomial& cumulative_pairs) {
  return Update(cumulative_pairs.Pairs(), sprt_.Llr(cumulative_pairs));
}

SprtResult SprtTracker::Update(const Trinomial& cumulative_games) {
  return Update(cumulative_games.Games(), sprt_.Llr(cumulative_games));
}

SprtResult SprtTracker::Update(std::int64_t samples, double llr) {
  if (samples < 0 || std::isnan(llr)) {
    throw std::invalid_argument(
        "SprtTracker::Update: samples = " + std::to_string(samples) +
        ", llr = " + std::to_string(llr) + "; samples must be >= 0 and llr a number");
  }
  // The steps below follow fishtest's update_SPRT line by line.
  if (samples % batch_size_ != 0) valid_ = false;
  if (valid_) {
    if (samples < last_update_) {
      valid_ = false;  // results were purged: the record no longer describes the walk
    } else if (samples == last_update_ + batch_size_) {
      if (llr < ref0_) {
        const double delta = llr - ref0_;
        m0_ += delta;
        sq0_ += delta * delta;
        ref0_ = llr;
      }
      if (llr > ref1_) {
        const double delta = llr - ref1_;
        m1_ += delta;
        sq1_ += delta * delta;
        ref1_ = llr;
      }
    } else if (samples != last_update_) {
      // Updates were skipped: restart the references from here.
      ref0_ = llr;
      ref1_ = llr;
    }
    last_update_ = samples;
  }
  // Expected overshoot past each bound: E[jump^2] / (2 E[jump]) over the ladder jumps.
  double o0 = 0.0;
  double o1 = 0.0;
  if (valid_) {
    if (m0_ != 0.0) o0 = -sq0_ / m0_ / 2.0;
    if (m1_ != 0.0) o1 = sq1_ / m1_ / 2.0;
  }
  SprtResult out;
  out.llr = llr;
  out.lower_bound = sprt_.lower_bound() + o0;
  out.upper_bound = sprt_.upper_bound() - o1;
  if (llr < out.lower_bound) {
    out.status = SprtStatus::kAcceptH0;
  } else if (llr > out.upper_bound) {
    out.status = SprtStatus::kAcceptH1;
  }
  return out;
}

}  // namespace pitchlab::stats
