#include "strategies/core/audited_team.h"

#include <cmath>

namespace pitchlab {

TeamCommand AuditedTeam::Decide(const TeamView& view) {
  const TeamCommand c = inner_->Decide(view);
  ++ticks_;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    const double step = has_last_ ? Distance(view.us[i].pos, last_pos_[i]) : 0.0;
    if (step < kJump) distance_[i] += step;
    last_pos_[i] = view.us[i].pos;
  }
  has_last_ = true;
  const LabelSet labels = inner_->Labels();
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    for (const double w : {c.wheels[i].left, c.wheels[i].right}) {
      if (!std::isfinite(w) || std::abs(w) > view.max_wheel_speed) {
        Record("robot " + std::to_string(i) + " wheel speed " + std::to_string(w));
      }
    }
    if (c.wheels[i].left != 0.0 || c.wheels[i].right != 0.0) ++moving_;
    if (c.roles[i] != kNoLabel && c.roles[i] >= labels.roles.size()) {
      Record("robot " + std::to_string(i) + " role label " + std::to_string(c.roles[i]));
    }
  }
  if (c.mode != kNoLabel && c.mode >= labels.modes.size()) {
    Record("mode label " + std::to_string(c.mode));
  }
  return c;
}

void AuditedTeam::Record(const std::string& what) {
  if (violations_++ == 0) first_ = "tick " + std::to_string(ticks_) + ": " + what;
}

}  // namespace pitchlab
