// The team's own header, as some teams had: the simulator's structs retyped with
// whoseBall for whosBall, and its own GLEFT/GRIGHT (goal-area lines, not the goals).
#ifndef TEAM_STRATEGY_H
#define TEAM_STRATEGY_H

#include <windows.h>
#include <stdio.h>

#define STRATEGY_API __declspec(dllexport)

const double GLEFT = 15.1255;
const double GRIGHT = 83.7932;

typedef struct { double x, y, z; } Vector3D;
typedef struct { long left, right, top, bottom; } Bounds;
typedef struct { Vector3D pos; double rotation; double velocityLeft, velocityRight; } Robot;
typedef struct { Vector3D pos; double rotation; } OpponentRobot;
typedef struct { Vector3D pos; } Ball;
typedef struct
{
	Robot home[5];
	OpponentRobot opponent[5];
	Ball currentBall, lastBall, predictedBall;
	Bounds fieldBounds, goalBounds;
	long gameState; //0,1,2,3,4,5
	long whoseBall; //0,1,2
	void *userData;
} Environment;

extern "C" STRATEGY_API void Create ( Environment *env );
extern "C" STRATEGY_API void Strategy ( Environment *env );
extern "C" STRATEGY_API void Destroy ( Environment *env );

#endif
