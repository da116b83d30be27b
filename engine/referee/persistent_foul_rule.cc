#include "engine/referee/persistent_foul_rule.h"

namespace pitchlab {

PersistentFoulRule::PersistentFoulRule(FoulKind foul, RestartKind restart,
                                       int persistence_ticks)
    : foul_(foul), restart_(restart), persistence_ticks_(persistence_ticks) {}

std::optional<Call> PersistentFoulRule::Observe(const TickFacts& facts) {
  violating_ = 0;
  for (int t = 0; t < kTeams; ++t) {
    if (Violates(facts, t)) {
      ++run_[t];
      violating_ |= 1u << t;
    } else {
      run_[t] = 0;
    }
  }
  for (int t = 0; t < kTeams; ++t) {  // home first: a fixed order keeps it deterministic
    if (run_[t] >= persistence_ticks_) {
      run_[t] = 0;
      return ViolationCall(t);
    }
  }
  return std::nullopt;
}

Call PersistentFoulRule::ViolationCall(int team) const {
  Call call;
  call.kind = CallKind::kFoul;
  call.team = team;
  call.foul = foul_;
  call.restart = restart_;
  call.restart_team = Opponent(team);
  call.rule = CallRuleOfFoul(foul_);
  return call;
}

void PersistentFoulRule::Reset() {
  run_ = {0, 0};
  violating_ = 0;
}

}  // namespace pitchlab
