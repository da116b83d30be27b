// The common shape of the area and contact fouls: a per-team condition that must hold
// on `persistence_ticks` consecutive ticks before it is called. A derived rule says
// whether a team violates the rule this tick (Violates() is called exactly once per team
// and tick, home first, so a rule may count its own runs there, as the goalkeeper
// charge does; such a rule overrides Reset() and calls this one).
//
// Counting: run(t) is the number of consecutive ticks, ending with this one, in which
// team t violated. The foul is called on the tick the run reaches persistence_ticks
// (persistence 1 = called at once). The run then starts again from zero, so a violation
// that goes on is called once per persistence window. If both teams reach their
// windows on the same tick, home's foul is returned and away's stays pending (called on
// the next tick unless the referee is reset, which a restart does).
#pragma once

#include <array>
#include <optional>

#include "engine/referee/rule.h"

namespace pitchlab {

class PersistentFoulRule : public Rule {
 public:
  // `restart` is the restart awarded to the non-offending team.
  PersistentFoulRule(FoulKind foul, RestartKind restart, int persistence_ticks);

  std::optional<Call> Observe(const TickFacts& facts) final;
  unsigned ViolatingTeams() const final { return violating_; }
  Call ViolationCall(int team) const final;
  void Reset() override;

  // Consecutive violating ticks of `team` so far (for tests and debugging).
  int run(int team) const { return run_[team]; }
  int persistence_ticks() const { return persistence_ticks_; }

 protected:
  // True when `team` violates the rule in this tick.
  virtual bool Violates(const TickFacts& facts, int team) const = 0;

 private:
  FoulKind foul_;
  RestartKind restart_;
  int persistence_ticks_;
  std::array<int, kTeams> run_{0, 0};
  unsigned violating_ = 0;
};

}  // namespace pitchlab
