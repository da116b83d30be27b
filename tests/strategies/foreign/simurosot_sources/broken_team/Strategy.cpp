#include "stdafx.h"
#include "Strategy.h"

	static record=2; // indented with a tab, as VC6 sources are

int Nearest(Environment* env)
{
	double best = 1e9;
	int k = 0;
	for (int i = 0; i < PLAYERS_PER_SIDE; i++) {
		double dx = env->home[i].pos.x - env->currentBall.pos.x;
		if (dx * dx < best) { best = dx * dx; k = i; }
	}
	if (i == PLAYERS_PER_SIDE) k = k + record;
	return k;
}

extern "C" STRATEGY_API void Create(Environment* env) { env->userData = 0; }
extern "C" STRATEGY_API void Destroy(Environment* env) { env->userData = 0; }
extern "C" STRATEGY_API void Strategy(Environment* env)
{
	env->home[Nearest(env)].velocityLeft = 100;
}
