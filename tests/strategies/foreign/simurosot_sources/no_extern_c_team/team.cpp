// Entry points without extern "C" and without the simulator's header: their names are
// C++ names, which the simulator (and pitchlab) cannot find.
#include "stdafx.h"
#include "simurosot_api.h"

void Create(Environment* env) { env->userData = 0; }
void Destroy(Environment* env) { env->userData = 0; }
void Strategy(Environment* env) { env->home[0].velocityLeft = 10; }
