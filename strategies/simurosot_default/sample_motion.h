// The SimuroSot sample team's motion helpers, re-implemented in its own style: plain
// functions on the SimuroSot structures
// (strategies/foreign/simurosot/sdk/simurosot_api.h), in inches, degrees and wheel units,
// writing a robot's velocityLeft/velocityRight. Written after reading the simulator's
// sample Strategy.cpp (SimuroSot v1.5a) as public FIRA team repositories keep it; not
// copied. Differences from the original, all deliberate:
//   - doubles throughout (the original truncates angles and speeds to int);
//   - Angle() stops inside its dead band (the original leaves the speeds unset there);
//   - NearBound2 and the turning of Goalie1/Defend/Attack2 use headings wrapped into
//     [-180, 180) consistently (the original mixes [0, 360) and raw values).
// Turning convention (the simulator's and pitchlab's): velocityRight > velocityLeft
// turns counter-clockwise, i.e. increases the rotation.
#pragma once

#include "engine/vec2.h"
#include "strategies/foreign/simurosot/sdk/simurosot_api.h"
#include "strategies/simurosot_default/sample_params.h"

namespace pitchlab::sample_team {

// Angles (degrees) are wrapped into [-180, 180) with pitchlab::WrapDegrees
// (engine/vec2.h). Direction from (x0, y0) to (x1, y1) in degrees, [-180, 180); 90 when
// they coincide (the sample's choice).
double DirectionDegrees(double x0, double y0, double x1, double y1);

// Sets both wheel commands.
void Velocity(Robot* robot, double vl, double vr);

// Go to a point. Heading error e to the target: |e| < goto_forward_angle drives
// forwards, |e| > goto_reverse_angle drives backwards (the back end leads, its error
// capped at goto_reverse_max_error), in between it turns in place (goto_spin_gain).
// Forward speed goto_speed * (1/(1+exp(-goto_ramp_rate d)) - goto_ramp_offset), so it
// slows down to a fifth of the cruising speed near the target, never stopping; the turn
// term gain * e is set by distance bands (goto_band1..4 -> goto_gain1..5), dropping to
// goto_near_gain when near and nearly facing the target.
void Position(Robot* robot, double x, double y, const SampleParams& p);

// Turn in place towards `angle` (degrees), whichever end is nearer: gain turn_wide_gain
// above turn_wide_angle of error, turn_narrow_gain above turn_narrow_angle, zero below.
void Angle(Robot* robot, double angle, const SampleParams& p);

// One-step linear ball prediction: predictedBall = currentBall + (currentBall -
// lastBall), i.e. where the ball will be next cycle if it keeps its velocity.
void PredictBall(Environment* env);

// The wall guard: writes (vl, vr) into the robot after dividing the positive (forward)
// wheel speeds by guard_divisor_y when within guard_margin_y of the top (bottom) bound
// while heading up (down) within [guard_heading_min, guard_heading_max], and by
// guard_divisor_x when within guard_margin_x of the left or right bound, whatever the
// heading. Bounds are env->fieldBounds. Reversing is never slowed (as in the sample).
void NearBound2(Robot* robot, double vl, double vr, const Environment* env,
                const SampleParams& p);

}  // namespace pitchlab::sample_team
