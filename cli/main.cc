// pitchlab: the command line. Each subcommand lives in cli/.
#include "cli/commands.h"

int main(int argc, char** argv) { return pitchlab::RunCli(argc, argv); }
