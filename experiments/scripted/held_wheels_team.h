// A scenario's team (`pitchlab scenario`): robots given held wheel speeds are driven by
// them on every tick, whatever happens (a scripted push, a pinned ball); the others by
// an inner team -- a strategy made from a spec -- or they stand still when there is
// none. The inner team decides for all five robots every tick, as in a match, so its
// own state (roles, timers) evolves as usual; only the held robots' wheels are
// replaced. Wheel speeds are in the robot's own frame (left, right in m/s), so they
// need no turning between the team's view and the world.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "engine/team.h"

namespace pitchlab {

class HeldWheelsTeam : public Team {
 public:
  using HeldWheels = std::array<std::optional<WheelCommand>, kRobotsPerTeam>;
  // `inner` may be null (robots without held wheels stay idle).
  HeldWheelsTeam(HeldWheels held, std::unique_ptr<Team> inner);

  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override;
  // The inner team's name, "+ held wheels (robots 1, 2)" when some are held; "idle"
  // or "held wheels" without an inner team.
  std::string Name() const override;

 private:
  HeldWheels held_;
  std::unique_ptr<Team> inner_;
};

}  // namespace pitchlab
