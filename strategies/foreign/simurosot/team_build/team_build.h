// `pitchlab simurosot build SRC_DIR -o team.so`: compiles the C and C++ sources of a
// SimuroSot team written for the simulator (Visual C++ 6 era) into a Linux shared
// library that `simurosot(lib=team.so)` plays, without editing them.
//
// What it does:
//   - compiles every .c (as C, with gcc) and .cpp/.cc/.cxx (as C++, g++ -std=gnu++14
//     -fpermissive) under SRC_DIR, -fPIC -O2, warnings off, with STRATEGY_EXPORTS
//     defined and the include path: the sources kit first
//     (strategies/foreign/simurosot/sdk: the drop-in Strategy.h, windows.h,
//     stdafx.h/StdAfx.h, fstream.h, iostream.h), then SRC_DIR, then case aliases (Windows
//     file names are not case-sensitive: an #include "Constants.h" of constants.h finds
//     it); a team's own header of a kit name (its own Strategy.h) wins, being next to the
//     file that includes it;
//   - checks the layout of Environment in a team's own header that declares it
//     (simurosot_layout_check.h), since a header with another layout compiles fine
//     and then reads every field from the wrong place;
//   - links with -shared -Wl,--no-undefined (so a Windows API call is an error now,
//     not a load failure later), and checks that Create, Strategy and Destroy are
//     exported with C linkage;
//   - when something fails, explains each known old-compiler problem in a sentence
//     with FILE:LINE and what to change (team_build_diagnostics.h), lists the other
//     errors as the compiler gave them, and writes the compiler's whole output to
//     OUTPUT.build.log.
#pragma once

#include <string>
#include <vector>

namespace pitchlab {

struct TeamBuildOptions {
  std::string source_dir;
  std::string output;                    // the library to write
  std::string cc = "gcc";                // C compiler
  std::string cxx = "g++";               // C++ compiler
  std::string cxx_std = "gnu++14";       // old code and newer code both compile
  std::vector<std::string> extra_flags;  // passed to every compile
  bool keep_build_dir = false;           // keep the objects and shims (for debugging)
};

struct TeamBuildResult {
  bool ok = false;
  std::string report;    // what was built, or what went wrong, for the user
  std::string log_path;  // the compiler's whole output
};

// Never throws for a team's problems (they are in the report); throws
// std::runtime_error when SRC_DIR does not exist or holds no source.
TeamBuildResult BuildTeam(const TeamBuildOptions& options);

}  // namespace pitchlab
