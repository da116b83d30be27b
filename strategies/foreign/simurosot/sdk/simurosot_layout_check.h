/* A compile-time check that a team's own declaration of the SimuroSot structs has the
 * layout pitchlab's loader passes (the simulator v1.5a's Strategy.h compiled for x86-64
 * Linux, where long and pointers are 8 bytes). Teams that bring their own Strategy.h or
 * constants.h include it after their structs:
 *
 *   #include "Strategy.h"                    // the team's own
 *   #include "simurosot_layout_check.h"     // fails to compile if a field moved
 *
 * A header that renames whosBall (some teams spell it whoseBall) says so first:
 *   #define SIMUROSOT_WHOSBALL_FIELD whoseBall
 *
 * Sizes and offsets (bytes):
 *   Vector3D 24; Bounds 32; Robot 48 (pos 0, rotation 24, velocityLeft 32,
 *   velocityRight 40); OpponentRobot 32 (rotation 24); Ball 24;
 *   Environment 560: home 0, opponent 240, currentBall 400, lastBall 424,
 *   predictedBall 448, fieldBounds 472, goalBounds 504, gameState 536, whosBall 544,
 *   userData 552.
 * A header with another layout (e.g. opponent[] after whosBall, or an extra `char
 * *display`) was written for another simulator build: its teams would read every field
 * after the first difference from the wrong place.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_LAYOUT_CHECK_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_LAYOUT_CHECK_H_

#include <stddef.h>

#ifndef SIMUROSOT_WHOSBALL_FIELD
#define SIMUROSOT_WHOSBALL_FIELD whosBall
#endif

#ifdef __cplusplus
#define SIMUROSOT_LAYOUT_ASSERT(cond, what) static_assert(cond, what)
#else
#define SIMUROSOT_LAYOUT_ASSERT(cond, what) _Static_assert(cond, what)
#endif

#define SIMUROSOT_LAYOUT_AT(type, field, offset)                \
  SIMUROSOT_LAYOUT_ASSERT(offsetof(type, field) == offset,      \
                          "SimuroSot layout: " #type "." #field \
                          " must be at byte " #offset)
#define SIMUROSOT_LAYOUT_SIZE(type, size)       \
  SIMUROSOT_LAYOUT_ASSERT(sizeof(type) == size, \
                          "SimuroSot layout: sizeof(" #type ") must be " #size " bytes")

SIMUROSOT_LAYOUT_SIZE(Vector3D, 24);
SIMUROSOT_LAYOUT_SIZE(Bounds, 32);
SIMUROSOT_LAYOUT_SIZE(Robot, 48);
SIMUROSOT_LAYOUT_AT(Robot, rotation, 24);
SIMUROSOT_LAYOUT_AT(Robot, velocityLeft, 32);
SIMUROSOT_LAYOUT_AT(Robot, velocityRight, 40);
SIMUROSOT_LAYOUT_SIZE(OpponentRobot, 32);
SIMUROSOT_LAYOUT_AT(OpponentRobot, rotation, 24);
SIMUROSOT_LAYOUT_SIZE(Ball, 24);
SIMUROSOT_LAYOUT_SIZE(Environment, 560);
SIMUROSOT_LAYOUT_AT(Environment, home, 0);
SIMUROSOT_LAYOUT_AT(Environment, opponent, 240);
SIMUROSOT_LAYOUT_AT(Environment, currentBall, 400);
SIMUROSOT_LAYOUT_AT(Environment, lastBall, 424);
SIMUROSOT_LAYOUT_AT(Environment, predictedBall, 448);
SIMUROSOT_LAYOUT_AT(Environment, fieldBounds, 472);
SIMUROSOT_LAYOUT_AT(Environment, goalBounds, 504);
SIMUROSOT_LAYOUT_AT(Environment, gameState, 536);
SIMUROSOT_LAYOUT_AT(Environment, SIMUROSOT_WHOSBALL_FIELD, 544);
SIMUROSOT_LAYOUT_AT(Environment, userData, 552);

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_LAYOUT_CHECK_H_ */
