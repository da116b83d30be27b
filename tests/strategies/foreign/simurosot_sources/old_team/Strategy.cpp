// Strategy.cpp : Defines the entry point for the DLL application.
//

#include "StdAfx.h"
#include "Strategy.h"
#include "geometry.h"
#include <fstream.h>
#include <math.h>

char myMessage[200]; //big enough???

BOOL APIENTRY DllMain( HANDLE hModule,
                       DWORD  ul_reason_for_call,
                       LPVOID lpReserved
					 )
{
    switch (ul_reason_for_call)
	{
		case DLL_PROCESS_ATTACH:
		case DLL_THREAD_ATTACH:
		case DLL_THREAD_DETACH:
		case DLL_PROCESS_DETACH:
			break;
    }
    return TRUE;
}

const double PI = 3.1415923;

typedef struct
{
	int ticks;
	ofstream* log;
} Mydata;

void Velocity ( Robot *robot, int vl, int vr )
{
	robot->velocityLeft = vl;
	robot->velocityRight = vr;
}

void GoTo ( Robot *robot, double x, double y )
{
	double desired = AngleTo(robot->pos.x, robot->pos.y, x, y);
	double error = desired - robot->rotation;
	while (error > 180) error -= 360;
	while (error < -180) error += 360;
	int turn = (int)(error * 0.8);
	Velocity(robot, 70 - turn, 70 + turn);
}

extern "C" STRATEGY_API void Create ( Environment *env )
{
	Mydata* p = new Mydata;
	p->ticks = 0;
	p->log = new ofstream("c:\\strategy\\log.txt");
	env->userData = (void*)p;
}

extern "C" STRATEGY_API void Destroy ( Environment *env )
{
	Mydata* p = (Mydata*)env->userData;
	if (p != NULL) {
		*p->log << "ticks " << p->ticks << endl;
		delete p->log;
		delete p;
	}
	env->userData = NULL;
}

extern "C" STRATEGY_API void Strategy ( Environment *env )
{
	Mydata* p = (Mydata*)env->userData;
	static int calls = 0;
	++calls;
	p->ticks++;
	switch (env->gameState)
	{
		case 0:
		case FREE_BALL:
		case PLACE_KICK:
		default:
			break;
	}
	double goal_x = env->home[0].pos.x < (FLEFTX + FRIGHTX) / 2 ? FRIGHTX : GLEFT;
	if (Distance(env->currentBall.pos.x, env->currentBall.pos.y, goal_x, (GTOPY + GBOTY) / 2) < 1)
		sprintf(myMessage, "near the goal");
	for (int i = 0; i < PLAYERS_PER_SIDE; i++)
		GoTo(&env->home[i], env->currentBall.pos.x, env->currentBall.pos.y);
}
