// `chaser`: the all-chase baseline. The goalkeeper holds a line just in front of its
// goal, tracking the ball within the goal mouth; every field robot goes for the ball
// and kicks it towards the opponents' goal, all at once (so they crowd it).
#include <algorithm>

#include "strategies/core/registry.h"
#include "strategies/skills/skills.h"

namespace pitchlab {
namespace {

constexpr std::uint8_t kGoalkeeper = 0;
constexpr std::uint8_t kChaser = 1;

const ParamTable& ChaserParams() {
  static const ParamTable table =
      ParamTable()
          .Double("keeper_line", 0.05, 0.0, 0.15, "m",
                  "goalkeeper's line: its centre's distance from the goal line")
          .Double("keeper_reach", 0.17, 0.0, 0.5, "m",
                  "farthest the goalkeeper goes from the goal's centre line")
          .Bool("wall_guard", true, "field robots slow down when driving into a wall")
          .Include(SkillParamTable());
  return table;
}

class Chaser : public Strategy {
 public:
  explicit Chaser(const ParamValues& values)
      : Strategy(values),
        keeper_line_(values.GetDouble("keeper_line")),
        keeper_reach_(values.GetDouble("keeper_reach")),
        wall_guard_(values.GetBool("wall_guard")),
        skills_(ReadSkillParams(values)) {}

  void Reset(std::uint64_t /*seed*/) override {}

  TeamCommand Decide(const TeamView& view) override {
    TeamCommand cmd;
    const double line_x = -view.field->HalfLength() + keeper_line_;
    cmd.wheels[0] = HoldLine(view, 0, line_x, -keeper_reach_, keeper_reach_, skills_);
    cmd.roles[0] = kGoalkeeper;
    const Vec2 goal = TheirGoalCentre(view);
    for (int i = 1; i < kRobotsPerTeam; ++i) {
      WheelCommand w = KickTowards(view, i, goal, skills_);
      if (wall_guard_) w = WallGuard(view, i, w, skills_);
      cmd.wheels[i] = w;
      cmd.roles[i] = kChaser;
    }
    return cmd;
  }

  LabelSet Labels() const override { return {{}, {"goalkeeper", "chaser"}}; }

 private:
  double keeper_line_;
  double keeper_reach_;
  bool wall_guard_;
  SkillParams skills_;
};

}  // namespace

PITCHLAB_REGISTER_STRATEGY(Chaser, "chaser",
                           "goalkeeper on its line; every field robot kicks the ball "
                           "towards the opponents' goal",
                           ChaserParams());

}  // namespace pitchlab
