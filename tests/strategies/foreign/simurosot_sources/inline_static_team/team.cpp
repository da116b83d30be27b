// Keeps a count in the static of an inline function, which g++ normally gives
// STB_GNU_UNIQUE binding (one object for every copy of the library in a process).
// A team that finds another team's Create in its count writes a NaN: a forfeit.
#include "Strategy.h"

inline long& CreatesSeen() {
	static long creates = 0;
	return creates;
}

extern "C" STRATEGY_API void Create ( Environment *env ) { ++CreatesSeen(); env->userData = NULL; }
extern "C" STRATEGY_API void Destroy ( Environment *env ) { env->userData = NULL; }
extern "C" STRATEGY_API void Strategy ( Environment *env )
{
	for (int i = 0; i < PLAYERS_PER_SIDE; i++) {
		double dx = env->currentBall.pos.x - env->home[i].pos.x;
		env->home[i].velocityLeft = dx > 0 ? 50 : -50;
		env->home[i].velocityRight = CreatesSeen() == 1 ? 40 : 0.0 / 0.0;
	}
}
