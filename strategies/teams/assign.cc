#include "strategies/teams/assign.h"

#include <algorithm>
#include <cmath>

#include "strategies/core/registry.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

SkillParams AssignSkillDefaults() {
  SkillParams s;
  s.max_speed = 3.0;
  return s;
}

}  // namespace

const ParamTable& AssignParamTable() {
  static const ParamTable table = [] {
    const AssignParams d;
    ParamTable t;
    t.Double("support_back", d.support_back, -0.3, 0.6, "m",
             "support point: this far behind the ball along x")
        .Double("support_side", d.support_side, 0.0, 0.8, "m",
                "support point: this far across from the ball, towards the open side")
        .Double("cover_distance", d.cover_distance, 0.1, 0.8, "m",
                "cover point: this far from the ball towards the own goal centre")
        .Double("back_line", d.back_line, 0.25, 1.0, "m",
                "back point's line: distance from the own goal line")
        .Double("back_reach", d.back_reach, 0.1, 0.8, "m",
                "farthest |y| of the back point")
        .Double("wrong_side_cost", d.wrong_side_cost, 0.0, 1.0, "m",
                "extra cost of the ball target for a robot ahead of the ball")
        .Double(
            "switch_cost", d.switch_cost, 0.0, 1.0, "m",
            "another assignment must be cheaper in total by this to replace the current")
        .Include(TeamKitTable(AssignSkillDefaults()));
    return t;
  }();
  return table;
}

AssignParams ReadAssignParams(const ParamValues& v) {
  AssignParams p;
  p.support_back = v.GetDouble("support_back");
  p.support_side = v.GetDouble("support_side");
  p.cover_distance = v.GetDouble("cover_distance");
  p.back_line = v.GetDouble("back_line");
  p.back_reach = v.GetDouble("back_reach");
  p.wrong_side_cost = v.GetDouble("wrong_side_cost");
  p.switch_cost = v.GetDouble("switch_cost");
  p.kit = ReadTeamKit(v);
  return p;
}

double AssignmentCost(const CostMatrix& cost, const Assignment& a) {
  double total = 0.0;
  for (int t = 0; t < kTargets; ++t) total += cost[a[t] - 1][t];
  return total;
}

namespace {

// The 24 assignments in lexicographic order, as std::next_permutation walks them (so
// the first of equally cheap ones still wins), listed once: walking them anew on every
// decision was ~5% of the instructions of a match between two assign teams.
const std::array<Assignment, 24>& AllAssignments() {
  static const std::array<Assignment, 24> all = [] {
    std::array<Assignment, 24> a{};
    Assignment perm{1, 2, 3, 4};
    int i = 0;
    do a[i++] = perm;
    while (std::next_permutation(perm.begin(), perm.end()));
    return a;
  }();
  return all;
}

}  // namespace

Assignment OptimalAssignment(const CostMatrix& cost, const Assignment* current,
                             double switch_cost) {
  const std::array<Assignment, 24>& all = AllAssignments();
  Assignment best = all[0];
  double best_cost = AssignmentCost(cost, best);
  for (std::size_t i = 1; i < all.size(); ++i) {
    const double c = AssignmentCost(cost, all[i]);
    if (c < best_cost) {
      best = all[i];
      best_cost = c;
    }
  }
  if (current != nullptr) {
    Assignment sorted = *current;
    std::sort(sorted.begin(), sorted.end());
    if (sorted == Assignment{1, 2, 3, 4} &&
        AssignmentCost(cost, *current) <= best_cost + switch_cost) {
      return *current;
    }
  }
  return best;
}

Assign::Assign(const ParamValues& values)
    : Strategy(values),
      p_(ReadAssignParams(values)),
      restart_(ReadRestartFollowUp(values)) {
  Reset(0);
}

void Assign::Reset(std::uint64_t /*seed*/) {
  restart_.Reset();
  assigned_ = false;
  assignment_ = {1, 2, 3, 4};
  support_side_ = 0;
  plan_ = {};
  ball_goer_ = -1;
}

LabelSet Assign::Labels() const {
  return {{"own_half", "their_half"}, {"goalkeeper", "ball", "support", "cover", "back"}};
}

std::array<Vec2, kTargets> Assign::Targets(const TeamView& view) {
  const FieldGeometry& f = *view.field;
  const double margin = 0.5 * view.robot_size;
  const Vec2 ball = view.ball.pos;
  std::array<Vec2, kTargets> t{};
  t[kBallTarget] = ball;
  // Support: on the side of the ball with more room.
  support_side_ = SideOf(-ball.y, support_side_, 0.1);
  // Never deeper than the back line: behind a ball near the own goal is the goal.
  const double back_x = -f.HalfLength() + p_.back_line;
  t[kSupportTarget] = ClampToField(f,
                                   {std::max(ball.x - p_.support_back, back_x),
                                    ball.y + support_side_ * p_.support_side},
                                   margin + 0.05);
  const Vec2 goal = OwnGoalCentre(view);
  Vec2 dir = (goal - ball).Normalized();
  if (dir == Vec2{}) dir = {-1.0, 0.0};
  const double cover = std::min(p_.cover_distance, 0.6 * Distance(goal, ball));
  t[kCoverTarget] = ClampToField(f, ball + dir * cover, margin);
  t[kBackTarget] = HoldLineTarget(view, -f.HalfLength() + p_.back_line, -p_.back_reach,
                                  p_.back_reach, p_.kit.skills);
  return t;
}

CostMatrix Assign::Costs(const TeamView& view,
                         const std::array<Vec2, kTargets>& targets) const {
  CostMatrix c{};
  for (int k = 0; k < kTargets; ++k) {
    const int r = k + 1;
    const Vec2 pos = view.us[r].pos;
    for (int t = 0; t < kTargets; ++t) c[k][t] = Distance(pos, targets[t]);
    const Interception meet = PredictInterception(view, r, p_.kit.skills);
    c[k][kBallTarget] = Distance(pos, meet.point);
    if (pos.x > view.ball.pos.x) c[k][kBallTarget] += p_.wrong_side_cost;
  }
  return c;
}

TeamCommand Assign::Decide(const TeamView& view) {
  const PrincipleParams& kit = p_.kit;
  const bool restart = restart_.Update(view);
  const std::array<Vec2, kTargets> targets = Targets(view);
  const CostMatrix cost = Costs(view, targets);
  assignment_ = OptimalAssignment(cost, restart || !assigned_ ? nullptr : &assignment_,
                                  p_.switch_cost);
  assigned_ = true;

  std::array<std::uint8_t, kRobotsPerTeam> roles{};
  plan_[0] = GoalkeeperIntent(view, kit);
  roles[0] = 0;
  const Vec2 ball = view.ball.pos;
  for (int t = 0; t < kTargets; ++t) {
    const int r = assignment_[t];
    roles[r] = static_cast<std::uint8_t>(t + 1);
    if (t == kBallTarget) {
      const ShotChoice shot = ball.x < 0.0 ? Clearance(view, TheirGoalCentre(view), kit)
                                           : GoalShot(view, kit);
      plan_[r] = GoForBall(view, r, shot, kit);
    } else {
      plan_[r] = MoveTo(view, r, OutsideOwnPenaltyArea(view, targets[t], kit), kit,
                        /*face_ball=*/true);
    }
  }
  restart_.Apply(view, plan_, kit);
  const int preferred =
      restart_.restart_robot() >= 0 ? restart_.restart_robot() : assignment_[kBallTarget];
  const std::uint8_t mode = ball.x < 0.0 ? 0 : 1;
  return FinishPlan(view, preferred, plan_, kit, mode, roles, &ball_goer_);
}

PITCHLAB_REGISTER_STRATEGY(
    Assign, "assign",
    "optimal role assignment: ball, support, cover and back points recomputed from "
    "the ball each tick, robots assigned by least total distance with a switching cost",
    AssignParamTable());

}  // namespace pitchlab
