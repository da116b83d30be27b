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
#include "strategies/core/registry.h"
#include "strategies/core/strategy.h"

namespace pitchlab {

using HeldWheels = std::array<std::optional<WheelCommand>, kRobotsPerTeam>;

// A Strategy, so that a definition (HeldWheelsDef) can make it for a job like any team.
class HeldWheelsTeam : public Strategy {
 public:
  // `inner` may be null (robots without held wheels stay idle).
  HeldWheelsTeam(HeldWheels held, std::unique_ptr<Team> inner);

  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override;
  // HeldWheelsName(held, the inner team's name).
  std::string Name() const override;

 private:
  HeldWheels held_;
  std::unique_ptr<Team> inner_;
};

// The inner team's name (`inner`, null: none) with "+ held wheels (robots 1, 2)" when
// some are held; "idle" or "held wheels (robots ...)" without an inner team.
std::string HeldWheelsName(const HeldWheels& held, const std::string* inner);

// The team as a strategy definition, so that a scenario is a job like any other
// (experiments/run/job.h): each Make() builds a HeldWheelsTeam over a new team from
// `inner` (null: none), named and spelt (canonical) HeldWheelsName. It is no registered
// strategy -- no spec text resolves to it -- so a job with it is played by this process
// only (experiments/run/mpi/wire.h, JobTravels).
StrategyDef HeldWheelsDef(const HeldWheels& held, StrategyDefPtr inner);

}  // namespace pitchlab
