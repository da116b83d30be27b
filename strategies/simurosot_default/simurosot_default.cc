// `simurosot_default`: the SimuroSot simulator's sample team, the paper's opponent (its
// "default team"): five constant roles, a goalkeeper shuttling across the goal mouth,
// two defenders shuttling parallel to the goal line each in its band, and two ball
// chasers that aim behind the ball and push it towards the opponents' goal, all with
// the sample's own controllers (strategies/simurosot_default/sample_roles.h, which
// lists where and why it departs from the sample: turning senses fixed, lines to come
// back to, robot 1 taking our restarts, chasers kept out of the own goal area).
//
// It works in the sample's units and frame: each tick the view is converted into a
// SimuroSot Environment (strategies/foreign/simurosot/coordinates.h) for the team
// defending the right goal, which is the side the sample was written for, with lastBall =
// the previous tick's ball and our colour blue; the sample's functions write wheel units,
// mapped back to m/s with 125 <-> the view's max_wheel_speed. Every constant is a
// declared, fixed parameter in those units
// (strategies/simurosot_default/sample_params.h). Roles: goalkeeper (robot 0), defender
// (1, 2), attacker (3, 4; and robot 1 while it takes a restart). No modes.
#include "strategies/core/registry.h"
#include "strategies/foreign/simurosot/coordinates.h"
#include "strategies/simurosot_default/sample_roles.h"

namespace pitchlab {
namespace {

class SimuroSotDefault : public Strategy {
 public:
  explicit SimuroSotDefault(const ParamValues& values)
      : Strategy(values), params_(sample_team::ReadSampleParams(values)) {}

  void Reset(std::uint64_t /*seed*/) override { has_last_ball_ = false; }

  TeamCommand Decide(const TeamView& view) override {
    constexpr simurosot::FieldSide kSide = simurosot::FieldSide::kRight;
    const Vector3D ball =
        simurosot::ToInches(view.ball.pos, kSide, simurosot::ExtentOf(view));
    // The view turns at half time, so the last ball of the first half is in another
    // frame.
    if (!has_last_ball_ || view.half != last_half_) last_ball_ = ball;
    Environment env{};
    simurosot::FillEnvironment(view, kSide, simurosot::TeamColour::kBlue, last_ball_,
                               &env);
    int roles[kRobotsPerTeam];
    sample_team::PlayDefaultTeam(&env, SIMUROSOT_BLUE_BALL, params_, roles);
    last_ball_ = ball;
    last_half_ = view.half;
    has_last_ball_ = true;

    TeamCommand cmd = simurosot::CommandFromEnvironment(env, view.max_wheel_speed);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      cmd.roles[i] = static_cast<std::uint8_t>(roles[i]);
    }
    return cmd;
  }

  LabelSet Labels() const override {
    return {{}, {"goalkeeper", "defender", "attacker"}};
  }

 private:
  sample_team::SampleParams params_;
  Vector3D last_ball_{};
  int last_half_ = 0;
  bool has_last_ball_ = false;
};

}  // namespace

PITCHLAB_REGISTER_STRATEGY(SimuroSotDefault, "simurosot_default",
                           "the SimuroSot sample team (the paper's opponent): goalkeeper "
                           "and two defenders shuttling on lines, two ball chasers",
                           sample_team::SampleParamTable());

}  // namespace pitchlab
