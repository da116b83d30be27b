// A team that checks another: it passes a strategy's commands through unchanged and
// records every command that breaks the team interface (engine/team.h): a wheel speed
// that is not finite or beyond the view's limit, a mode or role label outside the
// strategy's declared labels. The conformance tests run every registered strategy
// through it, and so can a user's own strategy.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/team.h"

namespace pitchlab {

class AuditedTeam : public Team {
 public:
  explicit AuditedTeam(std::unique_ptr<Team> inner) : inner_(std::move(inner)) {}

  void Reset(std::uint64_t seed) override {
    has_last_ = false;
    inner_->Reset(seed);
  }
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override { return inner_->Labels(); }
  std::string Name() const override { return inner_->Name(); }

  std::int64_t ticks() const { return ticks_; }
  // Robot-ticks with a wheel command other than (0, 0).
  std::int64_t moving_robot_ticks() const { return moving_; }
  // How far robot i moved (m): the path of its viewed position, restarts' jumps left
  // out (a step over kJump between two ticks is a placement, not a move).
  double distance(int robot) const { return distance_[robot]; }
  static constexpr double kJump = 0.2;  // (m)
  std::int64_t violations() const { return violations_; }
  // "tick 12: robot 3 wheel speed nan" ("" when there is none).
  const std::string& first_violation() const { return first_; }

 private:
  void Record(const std::string& what);

  std::unique_ptr<Team> inner_;
  std::int64_t ticks_ = 0;
  std::int64_t moving_ = 0;
  std::int64_t violations_ = 0;
  std::string first_;
  std::array<double, kRobotsPerTeam> distance_{};
  std::array<Vec2, kRobotsPerTeam> last_pos_{};
  bool has_last_ = false;
};

}  // namespace pitchlab
