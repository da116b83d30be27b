#include "..\StrategyShell\RobotSoccer.h"

int ShellVersion() { return 1; }
