#include "experiments/scripted/held_wheels_team.h"

#include <utility>

namespace pitchlab {

HeldWheelsTeam::HeldWheelsTeam(HeldWheels held, std::unique_ptr<Team> inner)
    : held_(held), inner_(std::move(inner)) {}

void HeldWheelsTeam::Reset(std::uint64_t seed) {
  if (inner_) inner_->Reset(seed);
}

TeamCommand HeldWheelsTeam::Decide(const TeamView& view) {
  TeamCommand cmd = inner_ ? inner_->Decide(view) : TeamCommand{};
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (held_[r]) cmd.wheels[r] = *held_[r];
  }
  return cmd;
}

LabelSet HeldWheelsTeam::Labels() const { return inner_ ? inner_->Labels() : LabelSet{}; }

std::string HeldWheelsTeam::Name() const {
  std::string robots;
  for (int r = 0; r < kRobotsPerTeam; ++r) {
    if (!held_[r]) continue;
    robots += (robots.empty() ? "" : ", ") + std::to_string(r);
  }
  if (!inner_) return robots.empty() ? "idle" : "held wheels (robots " + robots + ")";
  if (robots.empty()) return inner_->Name();
  return inner_->Name() + " + held wheels (robots " + robots + ")";
}

}  // namespace pitchlab
