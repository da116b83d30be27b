// `simurosot_default`, the SimuroSot sample team, on scripted team views: its roles,
// labels and parameters, with an ideal-kinematics stepper for closed-loop checks.
#include <gtest/gtest.h>

#include <cmath>

#include "strategies/core/registry.h"
#include "strategies/foreign/simurosot/coordinates.h"
#include "strategies/simurosot_default/sample_params.h"
#include "tests/strategies/foreign/simurosot_test_util.h"

namespace pitchlab {
namespace {

using sample_team::SampleParams;
using simurosot::FieldSide;
using testing::ParkedView;
using testing::StepKinematics;

std::unique_ptr<Strategy> DefaultTeam() {
  std::unique_ptr<Strategy> team = MakeStrategy("simurosot_default");
  team->Reset(1);
  return team;
}

// Metres in front of our goal line for `inches`.
double LineX(double inches) { return -1.10 + inches * simurosot::kMetresPerInch; }

// The band [low, high] (Ay inches below fieldBounds.top, in the sample's frame) as
// view y (metres), low end first.
std::pair<double, double> BandInView(double low, double high) {
  const double top = simurosot::FieldBounds().top;
  const double a = simurosot::FromInches({50, top - low, 0}, FieldSide::kRight).y;
  const double b = simurosot::FromInches({50, top - high, 0}, FieldSide::kRight).y;
  return {std::min(a, b), std::max(a, b)};
}

TEST(SimuroSotDefaultTest, LabelsItsFiveConstantRoles) {
  auto team = DefaultTeam();
  const LabelSet labels = team->Labels();
  ASSERT_EQ(labels.roles.size(), 3u);
  EXPECT_EQ(labels.roles[0], "goalkeeper");
  EXPECT_EQ(labels.roles[1], "defender");
  EXPECT_EQ(labels.roles[2], "attacker");
  EXPECT_TRUE(labels.modes.empty());
  const TeamCommand cmd = team->Decide(ParkedView());
  EXPECT_EQ(cmd.roles[0], 0);
  EXPECT_EQ(cmd.roles[1], 1);
  EXPECT_EQ(cmd.roles[2], 1);
  EXPECT_EQ(cmd.roles[3], 2);
  EXPECT_EQ(cmd.roles[4], 2);
  EXPECT_EQ(cmd.mode, kNoLabel);
}

TEST(SimuroSotDefaultTest, RobotOneKicksOurPenaltyAndIsLabelledAttacker) {
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  v.game_state = GameState::kPenaltyKick;
  v.restart_owner = RestartOwner::kUs;
  v.ball.pos = {0.725, 0.0};
  v.us[1].pos = {0.65, 0.0};  // where the referee puts the kicker, facing +x
  const TeamCommand ours = team->Decide(v);
  EXPECT_EQ(ours.roles[1], 2);          // attacker
  EXPECT_GT(ours.wheels[1].left, 0.0);  // straight at the ball
  EXPECT_DOUBLE_EQ(ours.wheels[1].left, ours.wheels[1].right);
  v.restart_owner = RestartOwner::kThem;
  const TeamCommand theirs = team->Decide(v);
  EXPECT_EQ(theirs.roles[1], 1);  // back to defending
}

TEST(SimuroSotDefaultTest, TheGoalkeeperClearsOurGoalKick) {
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  v.game_state = GameState::kGoalKick;
  v.restart_owner = RestartOwner::kUs;
  // The referee's placement: the goalkeeper between the goal line and the ball, both
  // in the goal area, facing the field.
  v.us[0].pos = {-1.06, 0.0};
  v.ball.pos = {-0.99, 0.0};
  const WheelCommand kick = team->Decide(v).wheels[0];
  EXPECT_GT(kick.left, 0.0);  // drives out through the ball
  EXPECT_DOUBLE_EQ(kick.left, kick.right);
  // In play it goes back to shuttling on its line (here: turning to face along it).
  v.game_state = GameState::kPlay;
  const WheelCommand hold = team->Decide(v).wheels[0];
  EXPECT_DOUBLE_EQ(hold.left + hold.right, 0.0);
}

TEST(SimuroSotDefaultTest, EveryConstantIsAFixedParameter) {
  const StrategyInfo* info = FindStrategy("simurosot_default");
  ASSERT_NE(info, nullptr);
  EXPECT_GT(info->params->size(), 40u);
  for (const ParamSpec& spec : *info->params) EXPECT_FALSE(spec.tunable) << spec.name;
  // A parameter changes behaviour: a slower chaser.
  auto slow = MakeStrategy("simurosot_default(attack_speed=50)");
  TeamView v = ParkedView();
  v.ball.pos = {0.3, 0.0};
  v.us[3].pos = {0.0, 0.0};
  v.us[3].heading = 0.0;
  EXPECT_NEAR(slow->Decide(v).wheels[3].left, 50.0 / 125.0 * v.max_wheel_speed, 1e-9);
  EXPECT_NEAR(DefaultTeam()->Decide(v).wheels[3].left, 100.0 / 125.0 * v.max_wheel_speed,
              1e-9);
}

TEST(SimuroSotDefaultTest, GoalkeeperStaysOnItsLineInTheGoalMouthTrackingTheBall) {
  const SampleParams p;
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  const double line = LineX(p.keeper_line);
  v.us[0].pos = {line, 0.0};
  v.us[0].heading = kPi / 2;
  const double half_mouth = 0.20;
  // Its band is the goal mouth (Ay 27 ... 43 in); a bang-bang shuttle may overrun the
  // band's end by one tick's travel.
  const auto band = BandInView(p.keeper_low, p.keeper_high);
  const double overrun = p.shuttle_speed / 125.0 * v.max_wheel_speed * v.dt + 0.002;
  EXPECT_NEAR(band.first, -half_mouth, 0.01);
  EXPECT_NEAR(band.second, half_mouth, 0.01);
  double worst_track = 0.0;
  for (int t = 0; t < 600; ++t) {
    // The ball sweeps across the field's width at 0.3 m/s in front of the goal.
    const double phase = v.time * 0.3;
    const double y = 0.8 * std::sin(phase / 0.8);
    v.ball.pos = {-0.6, y};
    v.ball.vel = {0.0, 0.3 * std::cos(phase / 0.8)};
    StepKinematics(v, team->Decide(v));
    const Vec2 k = v.us[0].pos;
    ASSERT_NEAR(k.x, line, 0.03) << "tick " << t;
    ASSERT_GE(k.y, band.first - overrun) << "tick " << t;
    ASSERT_LE(k.y, band.second + overrun) << "tick " << t;
    if (t > 60 && std::abs(y) < half_mouth - 0.05) {
      worst_track = std::max(worst_track, std::abs(k.y - y));
    }
  }
  EXPECT_LT(worst_track, 0.06);  // within a robot of the ball's y across the mouth
}

TEST(SimuroSotDefaultTest, GoalkeeperPushedOffItsLineComesBack) {
  const SampleParams p;
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  v.us[0].pos = {LineX(p.keeper_line) + 0.25, 0.1};  // 25 cm out, facing +x
  v.ball.pos = {0.0, 0.05};
  for (int t = 0; t < 240; ++t) StepKinematics(v, team->Decide(v));
  EXPECT_NEAR(v.us[0].pos.x, LineX(p.keeper_line), 0.06);
  EXPECT_NEAR(v.us[0].pos.y, 0.05, 0.06);
  EXPECT_NEAR(std::abs(std::sin(v.us[0].heading)), 1.0, 0.1);  // along the line
}

TEST(SimuroSotDefaultTest, DefendersStayInTheirBandsOnTheirLine) {
  const SampleParams p;
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  const double line = LineX(p.defender_line);
  v.us[1].pos = {line, -0.2};
  v.us[2].pos = {line, 0.2};
  v.us[1].heading = v.us[2].heading = kPi / 2;
  const auto band1 = BandInView(p.defender1_low, p.defender1_high);
  const auto band2 = BandInView(p.defender2_low, p.defender2_high);
  double min1 = 1, max1 = -1, min2 = 1, max2 = -1;
  for (int t = 0; t < 900; ++t) {
    // The ball circles the field.
    const double a = 0.5 * v.time;
    v.ball.pos = {0.6 * std::cos(a), 0.75 * std::sin(a)};
    StepKinematics(v, team->Decide(v));
    for (int d : {1, 2}) {
      ASSERT_NEAR(v.us[d].pos.x, line, p.defender_return_distance * 0.0254 + 0.02)
          << "defender " << d << " tick " << t;
    }
    min1 = std::min(min1, v.us[1].pos.y);
    max1 = std::max(max1, v.us[1].pos.y);
    min2 = std::min(min2, v.us[2].pos.y);
    max2 = std::max(max2, v.us[2].pos.y);
  }
  const double slack = 0.05;  // bang-bang overshoot at a band's end
  EXPECT_GE(min1, band1.first - slack);
  EXPECT_LE(max1, band1.second + slack);
  EXPECT_GE(min2, band2.first - slack);
  EXPECT_LE(max2, band2.second + slack);
  // ... and they use them: each covers most of its band as the ball goes round.
  EXPECT_GT(max1 - min1, 0.7 * (band1.second - band1.first));
  EXPECT_GT(max2 - min2, 0.7 * (band2.second - band2.first));
  // Robot 1 holds the lower side of the view, robot 2 the upper (the sample's frame is
  // the view turned by 180 degrees).
  EXPECT_LT(band1.first, band2.first);
}

TEST(SimuroSotDefaultTest, AttackersGoToTheBall) {
  auto team = DefaultTeam();
  TeamView v = ParkedView();
  v.ball.pos = {0.3, 0.2};
  v.us[3].pos = {-0.4, -0.5};
  v.us[4].pos = {0.8, 0.6};  // on the wrong side of the ball
  v.us[4].heading = kPi;
  double closest3 = 10, closest4 = 10;
  for (int t = 0; t < 240; ++t) {
    StepKinematics(v, team->Decide(v));
    closest3 = std::min(closest3, Distance(v.us[3].pos, v.ball.pos));
    closest4 = std::min(closest4, Distance(v.us[4].pos, v.ball.pos));
  }
  const double touch = 0.5 * v.robot_size + v.ball_radius;
  EXPECT_LT(closest3, touch);
  EXPECT_LT(closest4, touch);
}

TEST(SimuroSotDefaultTest, WallGuardSlowsAnAttackerDrivingIntoAWall) {
  auto team = DefaultTeam();
  const double full = 100.0 / 125.0 * 2.9;
  // Open field: the attacker faces the ball straight ahead (+y in the view).
  TeamView open = ParkedView();
  open.us[3].pos = {0.0, 0.0};
  open.us[3].heading = kPi / 2;
  open.ball.pos = {0.0, 0.08};
  const WheelCommand w_open = team->Decide(open).wheels[3];
  EXPECT_NEAR(w_open.left, full, 1e-9);
  EXPECT_NEAR(w_open.right, full, 1e-9);
  // The same near the wall at +y: NearBound2 divides the forward speeds by 3.
  TeamView wall = open;
  wall.us[3].pos = {0.0, 0.8};
  wall.ball.pos = {0.0, 0.86};
  team->Reset(1);
  const WheelCommand w_wall = team->Decide(wall).wheels[3];
  EXPECT_NEAR(w_wall.left, full / 3.0, 1e-9);
  EXPECT_NEAR(w_wall.right, full / 3.0, 1e-9);
}

TEST(SimuroSotDefaultTest, UsesTheOneStepPredictionWhenAskedTo) {
  // A ball moving fast across the attacker's path: aiming at the prediction turns it
  // differently from aiming at the current ball.
  auto plain = MakeStrategy("simurosot_default");
  auto predicting = MakeStrategy("simurosot_default(attack_predicts=true)");
  TeamView v = ParkedView();
  v.us[3].pos = {0.0, 0.0};
  v.ball.pos = {0.3, 0.0};
  plain->Decide(v);
  predicting->Decide(v);
  v.ball.pos = {0.3, 0.1};  // moved 10 cm in a tick: the prediction is 10 cm further
  const WheelCommand a = plain->Decide(v).wheels[3];
  const WheelCommand b = predicting->Decide(v).wheels[3];
  EXPECT_NE(a.left - a.right, b.left - b.right);
}

}  // namespace
}  // namespace pitchlab
