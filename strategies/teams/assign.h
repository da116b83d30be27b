// `assign`: role targets from the ball, robots to them by optimal assignment. Every
// tick four target points are recomputed from the ball -- the ball (where the robot
// can meet it), support (beside and behind the ball, on the side away from it),
// cover (between the ball and the own goal) and back (a line in front of the own
// penalty area, tracking the ball) -- and the four field robots are assigned to them
// by the least total cost (the sum of distances, the ball's counted from the robot's
// interception point, plus wrong_side_cost for a robot ahead of the ball, which must
// go round it to kick it forward), minimised
// exhaustively over the 24 permutations in lexicographic order (lowest on ties, so by
// index). The current assignment is kept unless another is cheaper by switch_cost, so
// roles do not flicker. The ball robot shoots at the goal in the opponent half and
// clears forward in its own; the others go to their points (kept out of the own
// penalty area, which the ball robot and the goalkeeper fill). The support point is
// never deeper than the back line. Deterministic, RNG-free.
#pragma once

#include <array>
#include <cstdint>

#include "strategies/teams/team_kit.h"

namespace pitchlab {

struct AssignParams {
  double support_back = 0.20;     // support point: behind the ball along x (m)
  double support_side = 0.35;     // ... and across from it, away from the ball's wall (m)
  double cover_distance = 0.30;   // cover point: from the ball towards the own goal (m)
  double back_line = 0.45;        // back point's line, from the own goal line (m)
  double back_reach = 0.35;       // farthest |y| on it (m)
  double wrong_side_cost = 0.15;  // ball target: extra cost for a robot ahead of the ball
                                  //   (it must go round it to kick forward) (m)
  double switch_cost = 0.10;      // another assignment must be cheaper by this (m)
  PrincipleParams kit;
};

const ParamTable& AssignParamTable();
AssignParams ReadAssignParams(const ParamValues& values);

// The four targets, in the order of their roles.
enum AssignTarget : int { kBallTarget = 0, kSupportTarget, kCoverTarget, kBackTarget };
inline constexpr int kTargets = 4;
// robot (1-4) for each target.
using Assignment = std::array<int, kTargets>;
// cost[k][t]: the cost of field robot k + 1 going to target t.
using CostMatrix = std::array<std::array<double, kTargets>, kTargets>;

// The assignment of least total cost over every permutation, lexicographic order, the
// first of equal totals; `current` (if valid) is kept unless one is cheaper by more
// than `switch_cost`.
Assignment OptimalAssignment(const CostMatrix& cost, const Assignment* current,
                             double switch_cost);
// The sum of the assignment's costs.
double AssignmentCost(const CostMatrix& cost, const Assignment& a);

class Assign : public Strategy {
 public:
  explicit Assign(const ParamValues& values);
  void Reset(std::uint64_t seed) override;
  TeamCommand Decide(const TeamView& view) override;
  LabelSet Labels() const override;

  // The target points (kTargets, in AssignTarget order) for this view.
  std::array<Vec2, kTargets> Targets(const TeamView& view);
  CostMatrix Costs(const TeamView& view, const std::array<Vec2, kTargets>& targets) const;

  // State after the last Decide, for tests.
  const Assignment& assignment() const { return assignment_; }
  const Plan& plan() const { return plan_; }
  int ball_goer() const { return ball_goer_; }

 private:
  AssignParams p_;
  RestartTracker restart_;
  bool assigned_ = false;
  Assignment assignment_{1, 2, 3, 4};
  int support_side_ = 0;
  Plan plan_{};
  int ball_goer_ = -1;
};

}  // namespace pitchlab
