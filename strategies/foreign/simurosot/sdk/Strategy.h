/* A drop-in for the FIRA SimuroSot simulator v1.5a's Strategy.h, so that team sources
 * written for it compile unchanged on Linux (`pitchlab simurosot build` puts this folder
 * first on the include path). What it declares is the original's, in the original's
 * order (strategies/foreign/simurosot/README.md, Building team sources):
 *   - the export macro: STRATEGY_API is __declspec(dllexport) when STRATEGY_EXPORTS is
 *     defined (`pitchlab simurosot build` defines it), __declspec(dllimport) otherwise;
 *     both mean what simurosot_declspec.h makes of them;
 *   - #include <string.h> and <stdio.h> (teams call strcpy, fopen, fprintf...);
 *   - PLAYERS_PER_SIDE = 5; the gameState names FREE_BALL = 1, PLACE_KICK = 2,
 *     PENALTY_KICK = 3, FREE_KICK = 4, GOAL_KICK = 5 (0, play, has no name); the
 *     whosBall names ANYONES_BALL = 0, BLUE_BALL = 1, YELLOW_BALL = 2: `const long` in
 *     C++, as the original; in C (the original was C++ only) enumerators, so `case
 *     FREE_BALL:` still compiles;
 *   - the field constants (inches) FTOP, FBOT, GTOPY, GBOTY, GRIGHT, GLEFT, FRIGHTX,
 *     FLEFTX as `const double` (static in C);
 *   - the structs Vector3D, Bounds, Robot, OpponentRobot, Ball, Environment (from
 *     simurosot_api.h beside this file, so that this header and pitchlab's may be
 *     included together; their layout is checked at compile time) and MyStrategyProc;
 *   - Create, Strategy, Destroy with C linkage.
 * Differences from the original, none visible to a team that compiles against it:
 * the structs come from simurosot_api.h (which adds SIMUROSOT_-prefixed names only);
 * `extern "C"` is guarded by __cplusplus; and simurosot_declspec.h gives __declspec a
 * meaning off Windows.
 */
#ifndef Strategy_H
#define Strategy_H

#include "simurosot_declspec.h"

/* The standard AppWizard block for exporting from a DLL: the team's project defines
 * STRATEGY_EXPORTS. */
#ifdef STRATEGY_EXPORTS
#define STRATEGY_API __declspec(dllexport)
#else
#define STRATEGY_API __declspec(dllimport)
#endif

/* In the original's order. */
/* clang-format off */
#include <string.h>
#include <stdio.h>
/* clang-format on */

#include "simurosot_api.h"

#ifdef __cplusplus

const long PLAYERS_PER_SIDE = 5;

// gameState
const long FREE_BALL = 1;
const long PLACE_KICK = 2;
const long PENALTY_KICK = 3;
const long FREE_KICK = 4;
const long GOAL_KICK = 5;

// whosBall
const long ANYONES_BALL = 0;
const long BLUE_BALL = 1;
const long YELLOW_BALL = 2;

// global variables -- Useful field positions ... maybe???
const double FTOP = 77.2392;
const double FBOT = 6.3730;
const double GTOPY = 49.6801;
const double GBOTY = 33.9320;
const double GRIGHT = 97.3632;
const double GLEFT = 2.8748;
const double FRIGHTX = 93.4259;
const double FLEFTX = 6.8118;

#else /* C */

enum { PLAYERS_PER_SIDE = 5 };
enum { FREE_BALL = 1, PLACE_KICK = 2, PENALTY_KICK = 3, FREE_KICK = 4, GOAL_KICK = 5 };
enum { ANYONES_BALL = 0, BLUE_BALL = 1, YELLOW_BALL = 2 };

/* static, as C gives a file-scope const external linkage; unused is no warning. */
#if defined(__GNUC__)
#define SIMUROSOT_V15_CONSTANT static const double __attribute__((unused))
#else
#define SIMUROSOT_V15_CONSTANT static const double
#endif
SIMUROSOT_V15_CONSTANT FTOP = 77.2392;
SIMUROSOT_V15_CONSTANT FBOT = 6.3730;
SIMUROSOT_V15_CONSTANT GTOPY = 49.6801;
SIMUROSOT_V15_CONSTANT GBOTY = 33.9320;
SIMUROSOT_V15_CONSTANT GRIGHT = 97.3632;
SIMUROSOT_V15_CONSTANT GLEFT = 2.8748;
SIMUROSOT_V15_CONSTANT FRIGHTX = 93.4259;
SIMUROSOT_V15_CONSTANT FLEFTX = 6.8118;

#endif /* __cplusplus */

typedef void (*MyStrategyProc)(Environment*);

/* MUST BE IMPLEMENTED */
#ifdef __cplusplus
extern "C" {
#endif
/* implement this function to allocate user data and assign to Environment->userData */
STRATEGY_API void Create(Environment* env);
STRATEGY_API void Strategy(Environment* env);
/* implement this function to free user data created in Create (Environment*) */
STRATEGY_API void Destroy(Environment* env);
#ifdef __cplusplus
}
#endif

#endif /* Strategy_H */
