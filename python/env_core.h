// The Python environment's engine side (no Python here: the bindings are in
// python/bindings/): a match in which one team is driven from outside -- observe the
// view, then give the wheel commands -- and a batch of them stepped in parallel on TBB.
//
// A ControlledGame plays the same Match as every run does (engine/match.h): the driven
// team is an ExternalTeam that returns the commands it was given, the other team is a
// strategy built from its spec by the registry. Driven with the commands a strategy
// would have returned, it gives that strategy's game bit for bit (same hash, score and
// statistics as PlayGame, experiments/run/play_game.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/match.h"
#include "strategies/core/registry.h"

namespace pitchlab::python {

// The flat observation (float32, the driven team's own frame: it attacks towards +x):
//   [0, 4)    ball x, y (m), vx, vy (m/s)
//   [4, 34)   our robots 0..4 (0 = goalkeeper), each x, y (m), heading (rad),
//             vx, vy (m/s), angular velocity (rad/s)
//   [34, 64)  their robots 0..4, the same six values
//   [64, 70)  match time (s), half (0/1), game state (GameState), restart owner
//             (0 anyone, 1 us, 2 them), our score, their score
inline constexpr int kBodyValues = 6;
inline constexpr int kObsSize = 4 + 2 * kRobotsPerTeam * kBodyValues + 6;
inline constexpr int kActionSize = 2 * kRobotsPerTeam;  // left, right per robot
void WriteObservation(const TeamView& view, float* out);

// A team whose commands come from outside (the last SetCommand). An action that is no
// command (SetFailure: a NaN or an infinity) makes its next Decide throw TeamFailure, so
// the driven team forfeits as a C++ plugin or SimuroSot library that returns one does
// (strategies/foreign/plugin/plugin_team.cc): the match ends, Result().forfeit says why.
class ExternalTeam : public Team {
 public:
  explicit ExternalTeam(std::string name) : name_(std::move(name)) {}
  void Reset(std::uint64_t) override {}
  TeamCommand Decide(const TeamView&) override {
    if (!failure_.empty()) throw TeamFailure(failure_);
    return command_;
  }
  std::string Name() const override { return name_; }
  void SetCommand(const TeamCommand& command) {
    command_ = command;
    failure_.clear();
  }
  void SetFailure(std::string why) { failure_ = std::move(why); }

 private:
  std::string name_;
  TeamCommand command_;
  std::string failure_;
};

// "" when every value of `action` (kActionSize, robot-major) is finite, else the
// forfeit's reason, naming the first value that is not ("action[3] (robot 1, right
// wheel) = nan is not a finite number ...").
std::string NonFiniteAction(const double* action);

struct GameSetup {
  MatchConfig match;
  StrategyDefPtr opponent;
  int side = kHome;        // the driven team: kHome or kAway
  bool normalised = true;  // actions in [-1, 1] of max_wheel_speed (else m/s)
};

// What one step did, from the driven team's side.
struct StepOutcome {
  int goals_for = 0, goals_against = 0;  // this tick
  bool terminated = false;               // full time or a forfeit
  std::optional<Call> call;              // the referee's call of the tick
};

class ControlledGame {
 public:
  explicit ControlledGame(std::shared_ptr<const GameSetup> setup);
  ~ControlledGame();

  // A new match with `seed` (the same seed a run's job would have).
  void Reset(std::uint64_t seed);
  // One tick with `action` (kActionSize values, robot-major: l0 r0 l1 r1 ...).
  StepOutcome Step(const double* action);
  bool started() const { return match_ != nullptr; }
  bool finished() const { return match_ && match_->Finished(); }
  const TeamView& View() { return match_->NextView(setup_->side); }
  const Match& match() const { return *match_; }
  MatchResult Result() const { return match_->Result(); }
  std::uint64_t seed() const { return seed_; }
  const GameSetup& setup() const { return *setup_; }

 private:
  std::shared_ptr<const GameSetup> setup_;
  ExternalTeam driven_{"agent"};
  std::unique_ptr<Team> opponent_;
  std::unique_ptr<Match> match_;
  std::uint64_t seed_ = 0;
};

// n games stepped together: Step plays one tick of every game on TBB workers (the
// caller has released the GIL). A game that ends is reset at once with its next seed
// (auto-reset); its final observation and result are kept for that step.
class GameBatch {
 public:
  GameBatch(std::shared_ptr<const GameSetup> setup, int n);
  int size() const { return static_cast<int>(games_.size()); }
  // Resets game i with seeds[i]; writes the observations (n x kObsSize).
  void Reset(const std::vector<std::uint64_t>& seeds, float* obs);
  // actions: n x kActionSize. Writes obs (after auto-reset) and final_obs (before it),
  // fills outcomes[i] and, for each game that ended, results[i].
  void Step(const double* actions, float* obs, float* final_obs,
            std::vector<StepOutcome>& outcomes,
            std::vector<std::optional<MatchResult>>& results);
  ControlledGame& game(int i) { return *games_[i]; }
  std::int64_t episodes(int i) const { return episodes_[i]; }

 private:
  std::vector<std::unique_ptr<ControlledGame>> games_;
  std::vector<std::uint64_t> base_seeds_;
  std::vector<std::int64_t> episodes_;
};

// The seed of a game's next episode after `episode` auto-resets from `base`.
std::uint64_t EpisodeSeed(std::uint64_t base, std::int64_t episode);

}  // namespace pitchlab::python
