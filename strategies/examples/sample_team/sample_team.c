/* A small SimuroSot strategy of pitchlab's own, written the way old SimuroSot team
 * DLLs were (DllMain, __declspec(dllexport), Create/Strategy/Destroy with C linkage,
 * state in env->userData), in the simulator's inches and degrees. The tests build it as
 * a shared library and play it through `simurosot(lib=...)`:
 *
 *   gcc -shared -fPIC -I<pitchlab source> strategies/examples/sample_team/sample_team.c
 * -o team.so
 *
 * Play: home[0] keeps goal (on a line just in front of its goal line, at the y where
 * the ball is heading, within the goal mouth); home[1..4] chase the ball: each drives to
 * a point behind the ball on the line from the opponents' goal and then through the
 * ball. It works out which goal it defends from where its goalkeeper stands at the
 * first call and at every place kick (kick-offs put every robot in its own half), so it
 * plays on either side, and follows a change of ends at half time.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "strategies/foreign/simurosot/sdk/simurosot_api.h"
#include "strategies/foreign/simurosot/sdk/windows.h"

#define TEAM_API __declspec(dllexport)

static const double kPi = 3.14159265358979323846;
static const double kFieldMiddleX = (SIMUROSOT_FLEFTX + SIMUROSOT_FRIGHTX) / 2.0;
static const double kGoalMiddleY = (SIMUROSOT_GTOPY + SIMUROSOT_GBOTY) / 2.0;
/* The team's thresholds, declared to pitchlab below (SimuroSotParams), so that they
 * can be set, listed, tuned and swept: simurosot(lib=sample_team.so,behind_ball=6).
 * Each team has its own copy of the library, so these globals are its own. */
static double kKeeperLine = 3.0; /* goalkeeper in front of its goal line (in) */
static double kBehindBall = 4.0; /* chasers line up this far behind it (in) */
static double kPushAngle = 25.0; /* lined up within this: push (deg) */
static double kMaxSpeed = 110.0; /* wheel units */
static double kTurnGain = 1.2;   /* wheel units per degree */

typedef struct {
  int side_known;   /* set on the first Strategy call, renewed at place kicks */
  int defends_left; /* 1: own goal at x = FLEFTX */
  long ticks;       /* Strategy calls since Create */
} TeamData;

BOOL APIENTRY DllMain(HANDLE hModule, DWORD ul_reason_for_call, LPVOID lpReserved) {
  (void)hModule;
  (void)lpReserved;
  switch (ul_reason_for_call) {
    case DLL_PROCESS_ATTACH:
    case DLL_THREAD_ATTACH:
    case DLL_THREAD_DETACH:
    case DLL_PROCESS_DETACH:
      break;
  }
  return TRUE;
}

static double WrapDegrees(double d) {
  while (d >= 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

static double Clamp(double v, double lo, double hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

static void Velocity(Robot* robot, double vl, double vr) {
  robot->velocityLeft = Clamp(vl, -125.0, 125.0);
  robot->velocityRight = Clamp(vr, -125.0, 125.0);
}

/* Drive towards (x, y) at up to `speed`, backwards when the target is behind. */
static void GoTo(Robot* robot, double x, double y, double speed) {
  double dx = x - robot->pos.x, dy = y - robot->pos.y;
  double distance = sqrt(dx * dx + dy * dy);
  double error = WrapDegrees(atan2(dy, dx) * 180.0 / kPi - robot->rotation);
  double direction = 1.0, forward, turn;
  if (error > 90.0 || error < -90.0) { /* the back end leads */
    direction = -1.0;
    error = WrapDegrees(error + 180.0);
  }
  forward = direction * speed * cos(error * kPi / 180.0);
  if (distance < 8.0) forward *= distance / 8.0; /* slow down on arrival */
  turn = kTurnGain * error;
  Velocity(robot, forward - turn, forward + turn);
}

static void Goalkeeper(Robot* robot, const Environment* env, const TeamData* data) {
  double line_x = data->defends_left ? SIMUROSOT_FLEFTX + kKeeperLine
                                     : SIMUROSOT_FRIGHTX - kKeeperLine;
  double y =
      Clamp(env->predictedBall.pos.y, SIMUROSOT_GBOTY + 1.5, SIMUROSOT_GTOPY - 1.5);
  double dy = y - robot->pos.y;
  if (fabs(robot->pos.x - line_x) > 1.5 || fabs(dy) > 1.0) {
    GoTo(robot, line_x, y, 90.0);
  } else { /* in place: face along the goal line, ready to shuttle */
    double error = WrapDegrees(90.0 - robot->rotation);
    if (error > 90.0) error -= 180.0;
    if (error < -90.0) error += 180.0;
    Velocity(robot, -0.5 * error, 0.5 * error);
  }
}

static void Chaser(Robot* robot, const Environment* env, const TeamData* data) {
  double goal_x = data->defends_left ? SIMUROSOT_FRIGHTX : SIMUROSOT_FLEFTX;
  double bx = env->predictedBall.pos.x, by = env->predictedBall.pos.y;
  double gx = goal_x - bx, gy = kGoalMiddleY - by;
  double g = sqrt(gx * gx + gy * gy);
  double ux = g > 0.0 ? gx / g : 1.0, uy = g > 0.0 ? gy / g : 0.0; /* ball -> goal */
  double rx = robot->pos.x - bx, ry = robot->pos.y - by;           /* ball -> robot */
  double along = rx * ux + ry * uy;   /* > 0: robot between ball and goal */
  double across = -rx * uy + ry * ux; /* sideways distance from the line */
  double aim = atan2(by - robot->pos.y, bx - robot->pos.x) * 180.0 / kPi;
  double facing = WrapDegrees(aim - robot->rotation);
  if (along < 0.0 && fabs(across) < 2.5 && fabs(facing) < kPushAngle) {
    GoTo(robot, bx + 6.0 * ux, by + 6.0 * uy, kMaxSpeed); /* push through */
  } else if (along > -2.0) {                              /* wrong side: go round it */
    double side = across >= 0.0 ? 1.0 : -1.0;
    GoTo(robot, bx - kBehindBall * ux - 5.0 * side * uy,
         by - kBehindBall * uy + 5.0 * side * ux, kMaxSpeed);
  } else {
    GoTo(robot, bx - kBehindBall * ux, by - kBehindBall * uy, kMaxSpeed);
  }
}

SIMUROSOT_EXTERN_C TEAM_API void Create(Environment* env) {
  TeamData* data = (TeamData*)calloc(1, sizeof(TeamData));
  env->userData = data;
}

SIMUROSOT_EXTERN_C TEAM_API void Destroy(Environment* env) {
  free(env->userData);
  env->userData = NULL;
}

SIMUROSOT_EXTERN_C TEAM_API void Strategy(Environment* env) {
  TeamData* data = (TeamData*)env->userData;
  int i;
  if (data == NULL) return; /* Create was not called */
  if (!data->side_known || env->gameState == SIMUROSOT_PLACE_KICK) {
    data->defends_left = env->home[0].pos.x < kFieldMiddleX;
    data->side_known = 1;
  }
  ++data->ticks;
  /* One-step linear prediction, as the simulator's sample does. */
  env->predictedBall.pos.x = 2.0 * env->currentBall.pos.x - env->lastBall.pos.x;
  env->predictedBall.pos.y = 2.0 * env->currentBall.pos.y - env->lastBall.pos.y;

  Goalkeeper(&env->home[0], env, data);
  for (i = 1; i < SIMUROSOT_PLAYERS_PER_SIDE; ++i) Chaser(&env->home[i], env, data);
}

/* What pitchlab may set, list and tune (strategies/foreign/simurosot/README.md,
 * Parameters and labels): the thresholds above, at their defaults. */
static const SimuroSotParam kParams[] = {
    {"keeper_line", "double", 3.0, 0.5, 6.0, "in",
     "goalkeeper's line, in front of its goal line", 1},
    {"behind_ball", "double", 4.0, 1.0, 12.0, "in",
     "how far behind the ball chasers line up", 1},
    {"push_angle", "double", 25.0, 5.0, 60.0, "deg", "lined up within this angle: push",
     1},
    {"max_speed", "double", 110.0, 30.0, 125.0, "wheel", "chasers' wheel command", 1},
    {"turn_gain", "double", 1.2, 0.2, 5.0, "wheel/deg",
     "turn command per degree of error", 1},
    {NULL, NULL, 0, 0, 0, NULL, NULL, 0}};
static double* const kValues[] = {&kKeeperLine, &kBehindBall, &kPushAngle, &kMaxSpeed,
                                  &kTurnGain};

SIMUROSOT_EXTERN_C TEAM_API const SimuroSotParam* SimuroSotParams(void) {
  return kParams;
}

SIMUROSOT_EXTERN_C TEAM_API int SimuroSotSetParam(const char* name, double value) {
  int i;
  for (i = 0; kParams[i].name != NULL; ++i) {
    if (strcmp(kParams[i].name, name) == 0) {
      *kValues[i] = value;
      return 0;
    }
  }
  return 1;
}

/* Labels for replays and statistics: no tactic, two roles. */
static const char* const kRoleNames[] = {"keeper", "chaser", NULL};
static const SimuroSotLabelNames kLabelNames = {NULL, kRoleNames};

SIMUROSOT_EXTERN_C TEAM_API const SimuroSotLabelNames* SimuroSotLabels(void) {
  return &kLabelNames;
}

SIMUROSOT_EXTERN_C TEAM_API void SimuroSotCurrentLabels(
    const Environment* env, int* mode, int roles[SIMUROSOT_PLAYERS_PER_SIDE]) {
  int i;
  (void)env;
  *mode = -1;
  for (i = 0; i < SIMUROSOT_PLAYERS_PER_SIDE; ++i) roles[i] = i == 0 ? 0 : 1;
}
