// stdafx.cpp : source file that includes just the standard includes
//	Strategy.pch will be the pre-compiled header
//	stdafx.obj will contain the pre-compiled type information

#include "stdafx.h"
