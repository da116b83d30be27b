// Stand-in for FIRASim's include/configwidget.h (a Qt/VarTypes settings tree): CRobot
// reads only `cfg->robotSettings`, the team's .ini values. The harness fills it
// (harness.cc says which value comes from where).
#pragma once

#include <cmath>

struct RobotSettings {
  double RobotCenterFromKicker = 0;
  double RobotRadius = 0;
  double RobotHeight = 0;
  double BottomHeight = 0;
  double WheelRadius = 0;
  double WheelThickness = 0;
  double Wheel1Angle = 0;
  double Wheel2Angle = 0;
  double BallRadius = 0;  // the caster balls', not the game ball's
  double BallMass = 0;
  double BodyMass = 0;
  double WheelMass = 0;
  double WheelTangentFriction = 0;
  double WheelPerpendicularFriction = 0;
  double Wheel_Motor_FMax = 0;
};

class ConfigWidget {
 public:
  RobotSettings robotSettings;
};
