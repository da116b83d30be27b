// Scratch folders for strategies that run foreign code (strategies/foreign/simurosot/):
// each team's library runs in a working directory of its own, so the files it writes by a
// relative path -- or by a Windows path such as "c:\strategy\log.txt", which Linux
// reads as one odd relative file name -- land in its own folder, and teams playing at
// the same time never overwrite each other's files.
//
// The folders are made under the scratch root: OUT/scratch while a run with an output
// folder plays (experiments/run/game_run.h sets it), else the system's temp folder.
// Each folder is removed when its team is done with it. Which folder a team gets never
// affects a result.
#pragma once

#include <filesystem>
#include <string>

namespace pitchlab {

// Sets the root ("" = the system's temp folder) and returns the previous one.
std::string SetScratchRoot(std::string dir);
// The root in force (the temp folder when none is set).
std::filesystem::path ScratchRoot();

// Makes a new, empty folder "<root>/<stem>-<pid>-<n>" (the root too when missing) and
// returns its absolute path. Throws std::runtime_error naming it when it cannot.
std::filesystem::path MakeScratchDir(const std::string& stem);
// Removes `dir` and everything in it; errors are ignored (a folder left behind is
// harmless, and this runs in destructors).
void RemoveScratchDir(const std::filesystem::path& dir);

}  // namespace pitchlab
