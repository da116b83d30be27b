#include "strategies/principle/tactic.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pitchlab {

const char* TacticName(Tactic t) { return t == Tactic::kAttack ? "attack" : "defense"; }

TacticSelector::TacticSelector(double halfway_x, double hysteresis)
    : halfway_x_(halfway_x), hysteresis_(hysteresis) {
  if (!std::isfinite(halfway_x)) {
    throw std::invalid_argument("principle: halfway_x must be finite");
  }
  if (!std::isfinite(hysteresis) || hysteresis < 0.0) {
    throw std::invalid_argument("principle: tactic_hysteresis must be >= 0, got " +
                                std::to_string(hysteresis));
  }
}

Tactic TacticSelector::Update(double ball_x) {
  if (!current_) {
    current_ = ball_x > halfway_x_ ? Tactic::kAttack : Tactic::kDefense;
  } else if (*current_ == Tactic::kDefense && ball_x > halfway_x_ + hysteresis_) {
    current_ = Tactic::kAttack;  // E1: the ball is in the opponent half
  } else if (*current_ == Tactic::kAttack && ball_x < halfway_x_ - hysteresis_) {
    current_ = Tactic::kDefense;  // E2: the ball is in the home half
  }
  return *current_;
}

}  // namespace pitchlab
