// `zone`: a zone defence with a sweeper. Robots 1-3 each own a lane of the field along
// its length (left: y > lane_split, centre, right: y < -lane_split), in front of the
// sweeper's zone; robot 4, the sweeper, owns the zone behind the defensive line (x
// below sweeper_zone, from the own goal line) outside the goalkeeper's goal area. Only
// the owner of the zone the ball is in presses it (lane borders with hysteresis): in
// the home half it clears forward, in the opponent half it shoots at the goal. The
// other lane players hold their lanes' home spots, which slide along x with the ball
// (zone_depth behind it; kept out of the own penalty area); the sweeper holds its line
// behind the others, tracking the ball. Deterministic, RNG-free.
#pragma once

#include <array>
#include <cstdint>

#include "strategies/teams/team_kit.h"

namespace pitchlab {

struct ZoneParams {
  double lane_split = 0.30;  // |y| of the borders between the three lanes (m)
  double lane_y = 0.55;      // |y| of the two side lanes' home spots (m)
  double zone_hysteresis =
      0.05;                   // the ball must pass a border by this to change owner (m)
  double zone_depth = 0.20;   // lane home spots stay this far behind the ball (m)
  double zone_min_x = -0.50;  // lane home spots' x range (team frame, m)
  double zone_max_x = 0.60;
  double centre_lag = 0.15;     // the centre lane's home spot: a further lag along x (m)
  double sweeper_zone = 0.55;   // the sweeper's zone: x below this from the goal line (m)
  double sweeper_line = 0.45;   // the sweeper's line, from the own goal line (m)
  double sweeper_reach = 0.35;  // farthest |y| on it (m)
  double sweeper_step = 0.35;   // the line steps up with the ball by this fraction
  PrincipleParams kit;
};

const ParamTable& ZoneParamTable();
ZoneParams ReadZoneParams(const ParamValues& values);

class Zone : public Strategy {
 public:
  enum Role : std::uint8_t { kGoalkeeper = 0, kPressing, kHolding, kSweeper };
  static constexpr int kSweeperRobot = 4;

  explicit Zone(const ParamValues& values);
  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override;

  // The robot that owns the zone the ball is in (1-3: the lanes, 4: the sweeper's),
  // given the current owner (`current`, 0: none) for the hysteresis. Never 0.
  int ZoneOwner(const TeamView& view, Vec2 ball, int current) const;
  // A lane player's home spot in its lane (robot 1-3).
  Vec2 HomeSpot(const TeamView& view, int robot) const;
  // The x of the sweeper's line (team frame).
  double SweeperLineX(const TeamView& view) const;

  // State after the last Decide, for tests.
  int owner() const { return owner_; }
  const std::array<std::uint8_t, kRobotsPerTeam>& roles() const { return roles_; }
  const Plan& plan() const { return plan_; }
  int ball_goer() const { return ball_goer_; }

 private:
  ZoneParams p_;
  RestartTracker restart_;
  int owner_ = 0;
  std::array<std::uint8_t, kRobotsPerTeam> roles_{};
  Plan plan_{};
  int ball_goer_ = -1;
};

}  // namespace pitchlab
