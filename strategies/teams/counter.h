// `counter`: a fast counter-attacking team. A compact low block -- the goalkeeper and
// two blockers (robots 1, 2) near the own box -- and two forwards (robots 3, 4) that
// stay high in the opponent half. While the ball is in the home half (behind
// press_line, with hysteresis) the blocker nearer to it wins it and at once kicks it
// long to the lead point ahead of the more open forward (or along any forward line it
// is already lined up for), while the other blocker screens the goal; the forwards
// wait high and wide. Once the ball is past press_line the forward nearer to it
// attacks the goal and the other runs beside it for the rebound; the blockers hold
// their lines deep. Defaults to max_speed 3 m/s: its forwards outrun a defence that
// is coming back. Deterministic, RNG-free.
#pragma once

#include <array>
#include <cstdint>

#include "strategies/teams/team_kit.h"

namespace pitchlab {

struct CounterParams {
  double press_line = 0.0;         // x the ball must be behind for the block to press (m)
  double press_hysteresis = 0.05;  // the ball must pass press_line by this to switch (m)
  double block_line = 0.42;        // the blockers' deep line, from the own goal line (m)
  double block_reach = 0.35;       // farthest |y| on that line (m)
  double screen_distance = 0.38;   // the screening blocker: from the own goal centre
                                   //   towards the ball (m)
  double forward_x = 0.45;         // the forwards' waiting line (m, team frame)
  double forward_y = 0.40;         // their |y| there (m)
  double forward_shift = 0.3;      // their y follows the ball's by this fraction
  double lead = 0.25;  // the long kick aims this far ahead (+x) of the forward (m)
  double support_offset = 0.20;  // the running forward: behind the ball along x (m)
  double support_y = 0.35;       // ... and this far across from it (m)
  double switch_margin =
      0.06;  // another robot must be nearer by this to take the ball (m)
  PrincipleParams kit;
};

const ParamTable& CounterParamTable();
CounterParams ReadCounterParams(const ParamValues& values);

class Counter : public Strategy {
 public:
  enum Mode : std::uint8_t { kBlock = 0, kBreak = 1 };
  enum Role : std::uint8_t {
    kGoalkeeper = 0,
    kWinner,
    kScreen,
    kStriker,
    kRunner,
    kWaiting
  };

  explicit Counter(const ParamValues& values);
  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override;

  // State after the last Decide, for tests.
  Mode mode() const { return mode_; }
  const std::array<std::uint8_t, kRobotsPerTeam>& roles() const { return roles_; }
  const Plan& plan() const { return plan_; }
  int ball_goer() const { return ball_goer_; }
  const CounterParams& counter_params() const { return p_; }
  // Where the winning blocker kicks the ball: the lead point of the more open forward
  // (the one farther from its nearest opponent; robot 3 on ties).
  Vec2 CounterTarget(const TeamView& view) const;

 private:
  CounterParams p_;
  RestartTracker restart_;
  Mode mode_ = kBlock;
  bool mode_set_ = false;
  int winner_ = -1;
  int striker_ = -1;
  int runner_side_ = 0;
  std::array<std::uint8_t, kRobotsPerTeam> roles_{};
  Plan plan_{};
  int ball_goer_ = -1;
};

}  // namespace pitchlab
