// The paper's two tactics and the ball-zone rule that chooses between them: defense
// while the ball is in the home half (event E2), attack while it is in the opponent half
// (E1). The line between the zones is configurable (x = halfway_x, team frame) and the
// choice has hysteresis: the tactic changes only once the ball is more than
// `hysteresis` metres past the line, so a ball hovering on it does not make the team
// flicker between tactics (and re-assign its roles every tick).
#pragma once

#include <cstdint>
#include <optional>

namespace pitchlab {

// The values are the indices of the labels principle reports (its LabelSet's modes).
enum class Tactic : std::uint8_t { kDefense = 0, kAttack = 1 };

const char* TacticName(Tactic t);  // "defense", "attack"

class TacticSelector {
 public:
  // Throws std::invalid_argument when `hysteresis` is negative or either is not finite.
  TacticSelector(double halfway_x, double hysteresis);

  // Forgets the current tactic: the next Update decides from the ball alone (attack
  // when the ball is strictly past the line, defense otherwise).
  void Reset() { current_.reset(); }

  // The tactic for a ball at `ball_x` (team frame, m). With a current tactic it changes
  // to attack only when ball_x > halfway_x + hysteresis and to defense only when
  // ball_x < halfway_x - hysteresis.
  Tactic Update(double ball_x);

  std::optional<Tactic> current() const { return current_; }

 private:
  double halfway_x_;
  double hysteresis_;
  std::optional<Tactic> current_;
};

}  // namespace pitchlab
