#include "stdafx.h"

long Now()
{
	return (long)GetTickCount();
}
