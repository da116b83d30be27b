// `wall`: everyone guards the goal mouth. The goalkeeper holds a line just in front of
// its goal; two robots hold a line inside the penalty area and two a line just outside
// it, each pair side by side around the y where the ball will cross its line. Nobody
// goes for the ball. The lines default to places that respect the league's area rules
// (one defender in the goal area, at most three in the penalty area).
#include <algorithm>

#include "strategies/core/registry.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

constexpr std::uint8_t kGoalkeeper = 0;
constexpr std::uint8_t kWall = 1;

const ParamTable& WallParams() {
  static const ParamTable table =
      ParamTable()
          .Double("keeper_line", 0.05, 0.0, 0.15, "m",
                  "goalkeeper's line: its centre's distance from the goal line")
          .Double("keeper_reach", 0.17, 0.0, 0.5, "m",
                  "farthest the goalkeeper goes from the goal's centre line")
          .Double("inner_line", 0.25, 0.2, 0.5, "m",
                  "inner pair's line: distance from the goal line")
          .Double("inner_spacing", 0.10, 0.08, 0.5, "m",
                  "centre distance within the inner pair")
          .Double("inner_reach", 0.40, 0.1, 0.9, "m",
                  "farthest the inner pair's centre goes from the goal's centre line")
          .Double("outer_line", 0.45, 0.4, 1.0, "m",
                  "outer pair's line: distance from the goal line")
          .Double("outer_spacing", 0.20, 0.08, 0.8, "m",
                  "centre distance within the outer pair")
          .Double("outer_reach", 0.60, 0.1, 0.9, "m",
                  "farthest the outer pair's centre goes from the goal's centre line")
          .Include(SkillParamTable());
  return table;
}

class Wall : public Strategy {
 public:
  explicit Wall(const ParamValues& values)
      : Strategy(values),
        keeper_line_(values.GetDouble("keeper_line")),
        keeper_reach_(values.GetDouble("keeper_reach")),
        inner_{values.GetDouble("inner_line"), values.GetDouble("inner_spacing"),
               values.GetDouble("inner_reach")},
        outer_{values.GetDouble("outer_line"), values.GetDouble("outer_spacing"),
               values.GetDouble("outer_reach")},
        skills_(ReadSkillParams(values)) {}

  void Reset(std::uint64_t /*seed*/) override {}

  TeamCommand Decide(const TeamView& view) override {
    TeamCommand cmd;
    const double goal_line = -view.field->HalfLength();
    cmd.wheels[0] = HoldLine(view, 0, goal_line + keeper_line_, -keeper_reach_,
                             keeper_reach_, skills_);
    cmd.roles[0] = kGoalkeeper;
    HoldPair(view, inner_, 1, cmd);
    HoldPair(view, outer_, 3, cmd);
    return cmd;
  }

  LabelSet Labels() const override { return {{}, {"goalkeeper", "wall"}}; }

 private:
  struct Pair {
    double line, spacing, reach;
  };

  // Robots `first` and `first + 1` side by side on the pair's line. The pair's centre
  // follows the ball within +-(reach - spacing / 2), so neither robot passes the other.
  void HoldPair(const TeamView& view, const Pair& pair, int first,
                TeamCommand& cmd) const {
    const double x = -view.field->HalfLength() + pair.line;
    const double half = 0.5 * pair.spacing;
    const double centre_limit = std::max(0.0, pair.reach - half);
    for (int k = 0; k < 2; ++k) {
      const double offset = k == 0 ? -half : half;
      cmd.wheels[first + k] = HoldLine(view, first + k, x, -centre_limit + offset,
                                       centre_limit + offset, skills_, offset);
      cmd.roles[first + k] = kWall;
    }
  }

  double keeper_line_;
  double keeper_reach_;
  Pair inner_;
  Pair outer_;
  SkillParams skills_;
};

}  // namespace

PITCHLAB_REGISTER_STRATEGY(
    Wall, "wall",
    "everyone guards the goal mouth on lines in front of its goal, "
    "tracking the ball",
    WallParams());

}  // namespace pitchlab
