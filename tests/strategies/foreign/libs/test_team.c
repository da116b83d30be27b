/* Test teams for the SimuroSot loader's isolation (tests/CMakeLists.txt builds one
 * library per behaviour from this file, choosing it with one -D constant; no run-time
 * parameter). Every one plays the same simple way -- each robot drives towards the
 * ball -- until its fault, at Strategy call TEAM_FAULT_CALL (counted from 1 after
 * Create):
 *   TEAM_GLOBAL        keeps its state in globals and a function static, not userData,
 *                      and plays differently when its globals are not fresh
 *   TEAM_SEGFAULT      writes through a null pointer           (SIGSEGV)
 *   TEAM_SEGFAULT_CREATE  the same in Create
 *   TEAM_ABORT         calls abort()                           (SIGABRT)
 *   TEAM_EXIT          calls exit(3)
 *   TEAM_STACK         recurses until the stack overflows      (SIGSEGV)
 *   TEAM_LOOP          loops for ever
 *   TEAM_SLOW          sleeps 1 s in that call (over a short call_timeout)
 *   TEAM_SLOW_SEGFAULT sleeps 0.1 s in that call, then writes through a null pointer
 *                      (pitchlab is asleep on the futex by then: host_protocol.h)
 *   TEAM_NAN           writes a NaN wheel command
 *   TEAM_NO_STRATEGY   exports Create and Destroy only
 *   TEAM_DESTROY_FCLOSE_NULL  calls fclose(NULL) in Destroy, after the game
 *   TEAM_HOG           mallocs 512 MB at that call and writes it (over a small
 *                      memory_limit malloc fails and the write crashes)
 *   TEAM_FILES         writes its pid to "c:\strategy\team.txt" (a Windows path: one
 *                      file name in its working directory) in Create and checks it each
 *                      call; finding another team's pid it writes a NaN
 *   (none)             plays to the end
 * They are built without sanitizers, so that a crash is the crash it is.
 */
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "strategies/foreign/simurosot/sdk/simurosot_api.h"

#define TEAM_API SIMUROSOT_EXTERN_C SIMUROSOT_EXPORT

#ifndef TEAM_FAULT_CALL
#define TEAM_FAULT_CALL 30
#endif

typedef struct {
  long calls;
} TeamData;

#define TEAM_UNUSED __attribute__((unused))

static volatile uintptr_t g_zero = 0;
static long g_creates = 0; /* TEAM_GLOBAL: Creates this copy of the library has seen */
static long g_calls TEAM_UNUSED = 0; /* TEAM_GLOBAL: Strategy calls, all its teams' */

static TEAM_UNUSED void Crash(void) {
  volatile int* p = (volatile int*)g_zero; /* opaque: the compiler cannot trap it */
  *p = 1;
}

static TEAM_UNUSED int Recurse(int depth) {
  volatile char frame[1024];
  frame[0] = (char)depth;
  if (depth > (1 << 30)) return 0; /* never: the stack ends long before */
  return Recurse(depth + 1) + frame[0];
}

static TEAM_UNUSED void Chase(Environment* env, double speed, double turn_sign) {
  int i;
  for (i = 0; i < SIMUROSOT_PLAYERS_PER_SIDE; ++i) {
    Robot* r = &env->home[i];
    double dx = env->currentBall.pos.x - r->pos.x, dy = env->currentBall.pos.y - r->pos.y;
    double error = atan2(dy, dx) * 180.0 / 3.14159265358979 - r->rotation;
    while (error > 180.0) error -= 360.0;
    while (error < -180.0) error += 360.0;
    r->velocityLeft = speed - turn_sign * 0.8 * error;
    r->velocityRight = speed + turn_sign * 0.8 * error;
  }
}

TEAM_API void Create(Environment* env) {
  env->userData = calloc(1, sizeof(TeamData));
  ++g_creates;
#if defined(TEAM_SEGFAULT_CREATE)
  Crash();
#endif
#if defined(TEAM_FILES)
  {
    FILE* f = fopen("c:\\strategy\\team.txt", "w");
    if (f != NULL) {
      fprintf(f, "%ld\n", (long)getpid());
      fclose(f);
    }
  }
#endif
}

TEAM_API void Destroy(Environment* env) {
  free(env->userData);
  env->userData = NULL;
#if defined(TEAM_DESTROY_FCLOSE_NULL)
  fclose((FILE*)g_zero);
#endif
}

#if !defined(TEAM_NO_STRATEGY)
TEAM_API void Strategy(Environment* env) {
  TeamData* data = (TeamData*)env->userData;
  const long call = ++data->calls;
#if defined(TEAM_GLOBAL)
  static long s_ticks = 0; /* a function static: the same trap */
  ++s_ticks;
  ++g_calls;
  /* Speed from the shared counters, and the sense of turning from whether this copy
   * was fresh: a team that shares them with another plays another game. */
  Chase(env, 40.0 + (double)(g_calls % 50) + (double)(s_ticks % 7),
        g_creates == 1 ? 1.0 : -1.0);
  return;
#endif
  Chase(env, 60.0, 1.0);
  if (call != TEAM_FAULT_CALL) {
#if defined(TEAM_FILES)
    FILE* f = fopen("c:\\strategy\\team.txt", "r");
    long pid = 0;
    if (f != NULL) {
      if (fscanf(f, "%ld", &pid) != 1) pid = 0;
      fclose(f);
    }
    if (pid != (long)getpid()) env->home[0].velocityLeft = nan("");
#endif
    return;
  }
#if defined(TEAM_SEGFAULT)
  Crash();
#elif defined(TEAM_SLOW_SEGFAULT)
  usleep(100000);
  Crash();
#elif defined(TEAM_ABORT)
  abort();
#elif defined(TEAM_EXIT)
  exit(3);
#elif defined(TEAM_STACK)
  env->home[0].velocityLeft = Recurse(0);
#elif defined(TEAM_LOOP)
  {
    volatile long spin = 0;
    for (;;) ++spin;
  }
#elif defined(TEAM_SLOW)
  usleep(1000000);
#elif defined(TEAM_NAN)
  env->home[2].velocityRight = nan("");
#elif defined(TEAM_HOG)
  {
    const size_t size = (size_t)512 << 20;
    char* p = (char*)malloc(size);
    if (p == NULL) Crash();
    memset(p, 1, size);
    env->predictedBall.pos.z = p[size / 2];
    free(p);
  }
#endif
}
#endif
