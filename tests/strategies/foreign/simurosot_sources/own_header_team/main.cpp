#include "Strategy.h"

void Create ( Environment *env ) { env->userData = NULL; }
void Destroy ( Environment *env ) { env->userData = NULL; }
void Strategy ( Environment *env )
{
	for (int i = 0; i < 5; i++) {
		double dx = env->currentBall.pos.x - env->home[i].pos.x;
		env->home[i].velocityLeft = dx > 0 ? 60 : -60;
		env->home[i].velocityRight = env->whoseBall == 1 && env->home[i].pos.x > GLEFT ? 60 : 40;
	}
}
