/* The FIRA SimuroSot 5-vs-5 strategy interface (simulator v1.5a), as pitchlab declares
 * it for its own loader and for strategy libraries written for pitchlab. Plain C (also
 * valid C++). Every name pitchlab adds is prefixed SIMUROSOT_ (or SimuroSot), so this
 * header never clashes with a team's own constants; the simulator's own names
 * (FREE_BALL, BLUE_BALL, FTOP, GLEFT, STRATEGY_API, ...) come only with the drop-in
 * Strategy.h beside this file, for unchanged team sources (strategies/foreign/simurosot/
 * README.md, Building team sources). A new library may write
 *
 *   #include "strategies/foreign/simurosot/sdk/windows.h"   // BOOL, APIENTRY,
 * __declspec... #include "strategies/foreign/simurosot/sdk/simurosot_api.h"
 *
 *   SIMUROSOT_EXTERN_C SIMUROSOT_EXPORT void Strategy(Environment* env) { ... }
 *
 * The structs below are the simulator's, field for field (strategies/foreign/simurosot/
 * README.md, Structures); simurosot_layout_check.h, included at the end, checks every
 * size and offset at compile time (on x86-64 Linux: sizeof(Environment) = 560).
 *
 * Units and frame: inches and degrees, ABSOLUTE field coordinates (x to the right, y up,
 * origin outside the bottom-left corner: the walls are at the SIMUROSOT_FLEFTX/FRIGHTX/
 * FBOT/FTOP constants below); `rotation` in degrees, 0 = +x, counter-clockwise positive,
 * in [-180, 180). centimetres = (inches - FLEFTX or FBOT) * 2.54, which gives the
 * 220 x 180 cm field with a 40 cm goal. In the simulator the blue team defends the
 * right goal (x large) and the yellow team the left; pitchlab's loader follows that by
 * default (its `side` and `colour` parameters,
 * strategies/foreign/simurosot/simurosot_team.h).
 *
 * Wheel commands: Robot.velocityLeft / velocityRight, -125 ... +125 (125 = top speed;
 * larger finite values are clamped; a non-finite one forfeits the game). Positive
 * drives forward; velocityRight > velocityLeft turns counter-clockwise.
 *
 * Calls: Create(env) once before play (allocate env->userData there), Strategy(env) 60
 * times a second, Destroy(env) once at the end (free env->userData). The same
 * Environment object is passed every time, so userData, predictedBall and the previous
 * wheel commands stay as the library left them. Every team pitchlab plays gets its own
 * copy of the library (its own globals and statics), loaded afresh for each game.
 */
#ifndef PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_API_H_
#define PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_API_H_

#ifdef __cplusplus
#define SIMUROSOT_EXTERN_C extern "C"
#else
#define SIMUROSOT_EXTERN_C
#endif

/* What exports a strategy's entry points. */
#if defined(_WIN32)
#define SIMUROSOT_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define SIMUROSOT_EXPORT __attribute__((visibility("default")))
#else
#define SIMUROSOT_EXPORT
#endif

#define SIMUROSOT_PLAYERS_PER_SIDE 5

typedef struct {
  double x, y, z;
} Vector3D;

typedef struct {
  long left, right, top, bottom;
} Bounds;

typedef struct {
  Vector3D pos;
  double rotation;                    /* degrees */
  double velocityLeft, velocityRight; /* the outputs, -125 ... 125 */
} Robot;

typedef struct {
  Vector3D pos;
  double rotation; /* degrees */
} OpponentRobot;

typedef struct {
  Vector3D pos;
} Ball;

typedef struct {
  Robot home[SIMUROSOT_PLAYERS_PER_SIDE]; /* home[0] is the goalkeeper by convention */
  OpponentRobot opponent[SIMUROSOT_PLAYERS_PER_SIDE];
  Ball currentBall, lastBall, predictedBall; /* lastBall: the previous cycle's ball;
                                                predictedBall: scratch for the strategy */
  Bounds fieldBounds, goalBounds;            /* the constants below truncated to long */
  long gameState;                            /* SimuroSotGameState */
  long whosBall;                             /* SimuroSotWhosBall */
  void* userData;                            /* the strategy's own, kept between calls */
} Environment;

/* env->gameState (the simulator's Strategy.h names them FREE_BALL ... GOAL_KICK and
 * has no name for 0). */
enum SimuroSotGameState {
  SIMUROSOT_PLAY_ON = 0, /* the sample strategies write `case 0:` */
  SIMUROSOT_FREE_BALL = 1,
  SIMUROSOT_PLACE_KICK = 2,
  SIMUROSOT_PENALTY_KICK = 3,
  SIMUROSOT_FREE_KICK = 4,
  SIMUROSOT_GOAL_KICK = 5
};

/* env->whosBall: an absolute colour, not "ours" or "theirs" (ANYONES_BALL, BLUE_BALL,
 * YELLOW_BALL in the simulator's Strategy.h). */
enum SimuroSotWhosBall {
  SIMUROSOT_ANYONES_BALL = 0,
  SIMUROSOT_BLUE_BALL = 1,
  SIMUROSOT_YELLOW_BALL = 2
};

/* Field constants (inches), as the simulator's Strategy.h gives them (without the
 * prefix). */
#define SIMUROSOT_FTOP 77.2392    /* top wall */
#define SIMUROSOT_FBOT 6.3730     /* bottom wall */
#define SIMUROSOT_GTOPY 49.6801   /* upper goal post */
#define SIMUROSOT_GBOTY 33.9320   /* lower goal post */
#define SIMUROSOT_GRIGHT 97.3632  /* middle of the right goal's back wall */
#define SIMUROSOT_GLEFT 2.8748    /* middle of the left goal's back wall */
#define SIMUROSOT_FRIGHTX 93.4259 /* right wall (goal line) */
#define SIMUROSOT_FLEFTX 6.8118   /* left wall (goal line) */

/* The three entry points a strategy library exports, by these names. */
typedef void (*SimuroSotCreateFn)(Environment* env);
typedef void (*SimuroSotStrategyFn)(Environment* env);
typedef void (*SimuroSotDestroyFn)(Environment* env);

#define SIMUROSOT_CREATE_SYMBOL "Create"
#define SIMUROSOT_STRATEGY_SYMBOL "Strategy"
#define SIMUROSOT_DESTROY_SYMBOL "Destroy"

/* Optional exports: parameters pitchlab can set, list, tune and sweep, and labels
 * (tactic, roles) for replays and statistics (strategies/foreign/simurosot/README.md,
 * Parameters and labels). A library without them plays as before.
 *
 *   const SimuroSotParam* SimuroSotParams(void)
 *       the table, ended by an entry whose name is NULL;
 *   int SimuroSotSetParam(const char* name, double value)
 *       called once per declared parameter, after loading and before Create, with the
 *       spec's value (bool: 0 or 1); return 0, or non-zero to refuse (a forfeit);
 *   const SimuroSotLabelNames* SimuroSotLabels(void)
 *       the names of the modes (tactics) and roles the library reports;
 *   void SimuroSotCurrentLabels(const Environment* env, int* mode, int roles[5])
 *       after each Strategy call: indices into those names, -1 for none. */
typedef struct {
  const char* name;     /* [A-Za-z_][A-Za-z0-9_]*, not one of simurosot's own */
  const char* type;     /* "double", "int" or "bool" */
  double default_value; /* within [min, max] */
  double min, max;      /* inclusive bounds (ignored for bool) */
  const char* unit;     /* e.g. "in", "deg", "wheel"; "" when dimensionless */
  const char* help;     /* one line */
  int tunable;          /* non-zero: `pitchlab tune` may search it */
} SimuroSotParam;

typedef struct {
  const char* const* modes; /* NULL-terminated, or NULL for none */
  const char* const* roles;
} SimuroSotLabelNames;

typedef const SimuroSotParam* (*SimuroSotParamsFn)(void);
typedef int (*SimuroSotSetParamFn)(const char* name, double value);
typedef const SimuroSotLabelNames* (*SimuroSotLabelsFn)(void);
typedef void (*SimuroSotCurrentLabelsFn)(const Environment* env, int* mode,
                                         int roles[SIMUROSOT_PLAYERS_PER_SIDE]);

#define SIMUROSOT_PARAMS_SYMBOL "SimuroSotParams"
#define SIMUROSOT_SET_PARAM_SYMBOL "SimuroSotSetParam"
#define SIMUROSOT_LABELS_SYMBOL "SimuroSotLabels"
#define SIMUROSOT_CURRENT_LABELS_SYMBOL "SimuroSotCurrentLabels"

#include "simurosot_layout_check.h"

#endif /* PITCHLAB_STRATEGIES_SIMUROSOT_SDK_SIMUROSOT_API_H_ */
