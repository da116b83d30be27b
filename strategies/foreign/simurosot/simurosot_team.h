// `simurosot(lib=path/to/team.so)`: a team played by a strategy library written for the
// FIRA SimuroSot interface (strategies/foreign/simurosot/sdk/simurosot_api.h; parameters
// and conventions: strategies/foreign/simurosot/README.md).
//
// Life cycle: the spec is checked when it is resolved (the file exists; its content
// hash goes into `lib_hash`). Each Reset starts a fresh, private instance of the
// library (strategies/foreign/team_library.h: by default in a process of its own)
// and calls Create on a zeroed Environment (userData null); a later Reset calls Destroy
// first, so a reset really resets the library, globals included. Decide fills the
// Environment from the view and calls Strategy; the destructor calls Destroy.
//
// A library that fails -- cannot be loaded, crashes, exits, throws, takes longer than
// `call_timeout`, or writes a wheel command that is not a finite number -- makes Reset
// or Decide throw TeamFailure: the game ends there as a forfeit (engine/match.h).
//
// What the library sees each tick (strategies/foreign/simurosot/coordinates.h):
//   home[i], opponent[i]  positions (inches, z = 0) and rotations (degrees, [-180, 180))
//                         in SimuroSot's absolute frame for the goal it defends, chosen
//                         by `side` (default: the simulator's goal for `colour`, i.e.
//                         the right goal for blue, the left for yellow);
//   currentBall, lastBall the ball now and at the previous tick (the same on the first
//                         tick after Create);
//   predictedBall         refilled every tick with current + (current - last); the
//                         library may overwrite it;
//   fieldBounds {6, 93, 77, 6}, goalBounds {2, 97, 49, 33};
//   gameState             0 play, 1 free ball, 2 place kick, 3 penalty, 4 free kick,
//                         5 goal kick;
//   whosBall              0 anyone's, otherwise the absolute colour of the team the
//                         restart favours: ours is `colour` (blue = 1 by default, the
//                         other team yellow = 2);
//   userData              what Create left there;
//   velocityLeft/Right    what the library wrote last tick (0 before its first call):
//                         like the simulator, pitchlab only reads them, so a robot the
//                         library does not command keeps its last command.
// Wheel commands: velocityLeft/Right in -125 ... 125 (finite values beyond are
// clamped) map linearly onto -max_wheel_speed ... max_wheel_speed of the view.
//
// A library may declare parameters (a C table and a setter) and labels (sdk/
// simurosot_api.h): they are read when the spec is resolved (library_strategy.h), so
// `simurosot(lib=team.so,line=20)` is checked against the library's table, and the
// values are set before each Create; its labels reach replays and statistics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "strategies/core/strategy.h"
#include "strategies/foreign/library_description.h"
#include "strategies/foreign/simurosot/coordinates.h"
#include "strategies/foreign/team_library.h"

namespace pitchlab {

const ParamTable& SimuroSotParams();

class SimuroSotTeam : public Strategy {
 public:
  // `description`: what the library declared (null: nothing).
  SimuroSotTeam(const ParamValues& values,
                std::shared_ptr<const simurosot::LibraryDescription> description);
  ~SimuroSotTeam() override;

  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override { return description_->labels; }

  // The Environment as the library left it after its last call (for tests and tools;
  // only between a successful Reset and a failure).
  const Environment& environment() { return library_->env(); }

 private:
  void DestroyIfCreated();

  std::shared_ptr<const simurosot::LibraryDescription> description_;
  simurosot::LibraryOptions options_;
  bool in_process_ = false;
  simurosot::SideRule side_;
  simurosot::TeamColour colour_;
  std::unique_ptr<simurosot::TeamLibrary> library_;
  bool created_ = false;
  std::int64_t calls_ = 0;  // Strategy calls since Create
  Vector3D last_ball_{};    // the ball at the previous tick (inches)
  int last_half_ = 0;       // the half of that tick
  bool has_last_ball_ = false;
};

}  // namespace pitchlab
