// `pitchlab simurosot build SRC_DIR -o team.so`: builds an old SimuroSot team's C/C++
// sources, unchanged, into a library `simurosot(lib=team.so)` plays
// (strategies/foreign/simurosot/team_build/team_build.h). Exit 0 when built; 1 with the
// reasons when not.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "strategies/foreign/simurosot/team_build/team_build.h"

namespace pitchlab {

CommandRunner AddSimuroSotCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "simurosot", "Tools for FIRA SimuroSot team libraries (simurosot(lib=...))");
  cmd->require_subcommand(1);
  auto o = std::make_shared<TeamBuildOptions>();
  CLI::App* build = cmd->add_subcommand(
      "build",
      "Compile a SimuroSot v1.5a team's C/C++ sources (written for Visual C++ 6) into a "
      "Linux library, with drop-in Strategy.h, windows.h, stdafx.h, fstream.h; explains "
      "in plain words what it could not compile");
  build
      ->add_option("SRC_DIR", o->source_dir,
                   "Folder of the team's sources (searched "
                   "recursively for .c, .cpp, .cc, .cxx)")
      ->required();
  build->add_option("-o,--output", o->output, "The library to write, e.g. team.so")
      ->required();
  build->add_option("--cc", o->cc, "C compiler")->capture_default_str();
  build->add_option("--cxx", o->cxx, "C++ compiler")->capture_default_str();
  build->add_option("--std", o->cxx_std, "C++ dialect for the C++ sources")
      ->capture_default_str();
  build->add_option("--flag", o->extra_flags,
                    "An extra compiler flag for every source (repeatable), e.g. "
                    "--flag=-DMY_TEAM");
  build->add_flag("--keep-build-dir", o->keep_build_dir,
                  "Keep the folder of objects and headers (its path is printed)");
  return [o] {
    const TeamBuildResult r = BuildTeam(*o);
    (r.ok ? std::cout : std::cerr) << r.report;
    return r.ok ? 0 : 1;
  };
}

namespace {
PITCHLAB_REGISTER_COMMAND("simurosot", 80, AddSimuroSotCommand);
}  // namespace

}  // namespace pitchlab
