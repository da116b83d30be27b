// assign: the assignment is the optimum over all 24 permutations (checked against an
// independent enumeration on many matrices), ties go to the lowest permutation, the
// switching cost keeps the current one, and in play the roles do not flicker between
// two nearly equal situations.
#include "strategies/teams/assign.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "tests/strategies/teams/team_views.h"

namespace pitchlab {
namespace {

using test::DecideTicks;
using test::FarOpponents;
using test::MakeTeam;
using test::ScriptedView;

// The least total over every permutation, by recursion (not next_permutation).
double BruteForceMin(const CostMatrix& c, int t, std::array<bool, kTargets>& used) {
  if (t == kTargets) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kTargets; ++k) {
    if (used[k]) continue;
    used[k] = true;
    best = std::min(best, c[k][t] + BruteForceMin(c, t + 1, used));
    used[k] = false;
  }
  return best;
}

TEST(AssignTest, OptimalOverAllPermutations) {
  std::uint64_t state = 12345;
  auto next = [&state] {  // a fixed LCG: the same matrices every run
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
  };
  for (int trial = 0; trial < 200; ++trial) {
    CostMatrix c{};
    for (auto& row : c)
      for (double& x : row) x = 2.0 * next();
    const Assignment a = OptimalAssignment(c, nullptr, 0.0);
    std::array<bool, kTargets> used{};
    EXPECT_NEAR(AssignmentCost(c, a), BruteForceMin(c, 0, used), 1e-12) << trial;
    std::array<int, kTargets> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (Assignment{1, 2, 3, 4}));
  }
}

TEST(AssignTest, KnownMatricesAndTies) {
  CostMatrix anti{};
  for (int k = 0; k < kTargets; ++k)
    for (int t = 0; t < kTargets; ++t) anti[k][t] = (k + t == 3) ? 0.0 : 1.0;
  EXPECT_EQ(OptimalAssignment(anti, nullptr, 0.0), (Assignment{4, 3, 2, 1}));
  CostMatrix flat{};
  for (auto& row : flat) row.fill(0.5);
  EXPECT_EQ(OptimalAssignment(flat, nullptr, 0.0), (Assignment{1, 2, 3, 4}));
}

TEST(AssignTest, SwitchingCostKeepsTheCurrentAssignment) {
  CostMatrix c{};
  for (auto& row : c) row.fill(1.0);
  for (int k = 0; k < kTargets; ++k) c[k][k] = 0.0;  // identity costs 0
  const Assignment swapped{2, 1, 3, 4};              // costs 2
  EXPECT_EQ(OptimalAssignment(c, &swapped, 2.5), swapped);
  EXPECT_EQ(OptimalAssignment(c, &swapped, 1.5), (Assignment{1, 2, 3, 4}));
  const Assignment invalid{1, 1, 3, 4};
  EXPECT_EQ(OptimalAssignment(c, &invalid, 10.0), (Assignment{1, 2, 3, 4}));
}

TEST(AssignTest, TheRobotNearestTheBallGoesForItAndTheOthersTakeTheirPoints) {
  auto s = MakeTeam<Assign>("assign");
  const std::array<Vec2, kRobotsPerTeam> us{
      Vec2{-1.05, 0.0}, {-0.7, 0.0}, {0.1, 0.3}, {-0.3, -0.5}, {-0.4, 0.4}};
  const TeamView v = ScriptedView({0.2, 0.2}, us, FarOpponents());
  DecideTicks(*s, v);
  EXPECT_EQ(s->assignment()[kBallTarget], 2);
  EXPECT_EQ(s->ball_goer(), 2);
  EXPECT_EQ(s->assignment()[kBackTarget], 1);  // the deepest robot holds the back point
  const auto targets = s->Targets(v);
  for (int t = 1; t < kTargets; ++t) {
    const int r = s->assignment()[t];
    EXPECT_FALSE(s->plan()[r].goes_for_ball);
    EXPECT_NEAR(Distance(s->plan()[r].target, targets[t]), 0.0, 1e-12) << t;
  }
  // The cover point lies between the ball and the own goal.
  EXPECT_LT(targets[kCoverTarget].x, 0.2);
}

TEST(AssignTest, RolesDoNotFlickerBetweenNearlyEqualRobots) {
  const std::array<Vec2, kRobotsPerTeam> us{
      Vec2{-1.05, 0.0}, {-0.7, 0.0}, {-0.3, -0.1}, {0.3, -0.1}, {-0.4, 0.6}};
  constexpr double kBallY = -0.05;  // the support point stays on the +y side
  auto view_at = [&](double x) { return ScriptedView({x, kBallY}, us, FarOpponents()); };
  // Find where, with the ball moving from robot 2 to robot 3, the optimum without a
  // switching cost hands the ball role from one to the other.
  auto scan = MakeTeam<Assign>("assign");
  auto optimum_ball_robot = [&](double x) {
    const TeamView v = view_at(x);
    return OptimalAssignment(scan->Costs(v, scan->Targets(v)), nullptr, 0.0)[kBallTarget];
  };
  ASSERT_EQ(optimum_ball_robot(-0.25), 2);
  ASSERT_EQ(optimum_ball_robot(0.25), 3);
  double flip = 0.0;
  for (double x = -0.25; x < 0.25; x += 0.002) {
    if (optimum_ball_robot(x) != optimum_ball_robot(x + 0.002)) {
      flip = x + 0.001;
      break;
    }
  }
  // The ball jitters a centimetre either side of that point: the optimum without a
  // switching cost changes every tick, the team's assignment never.
  auto s = MakeTeam<Assign>("assign");
  TeamView v = view_at(flip - 0.01);
  DecideTicks(*s, v);
  const Assignment first = s->assignment();
  int optimum_changes = 0;
  int last_optimum = -1;
  for (int k = 1; k <= 20; ++k) {
    v.tick = k;
    v.ball.pos.x = flip + (k % 2 == 0 ? -0.01 : 0.01);
    DecideTicks(*s, v);
    EXPECT_EQ(s->assignment(), first) << k;
    const int optimum =
        OptimalAssignment(s->Costs(v, s->Targets(v)), nullptr, 0.0)[kBallTarget];
    if (last_optimum >= 0 && optimum != last_optimum) ++optimum_changes;
    last_optimum = optimum;
  }
  EXPECT_EQ(optimum_changes, 19);
  // Without a switching cost the team follows that optimum.
  auto t = MakeTeam<Assign>("assign(switch_cost=0)");
  int changes = 0;
  int last = -1;
  for (int k = 0; k <= 20; ++k) {
    v.tick = k;
    v.ball.pos.x = flip + (k % 2 == 0 ? -0.01 : 0.01);
    DecideTicks(*t, v);
    if (last >= 0 && t->assignment()[kBallTarget] != last) ++changes;
    last = t->assignment()[kBallTarget];
  }
  EXPECT_EQ(changes, 20);
}

}  // namespace
}  // namespace pitchlab
