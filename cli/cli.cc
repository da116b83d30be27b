#include <iostream>
#include <optional>
#include <stdexcept>

#include "base/text_file.h"
#include "experiments/run/mpi/cluster.h"
#include "cli/commands.h"
#include "cli/config_command.h"

namespace pitchlab {

namespace {

int RunCommand(int argc, char** argv) {
  SetInvocation(argc, argv);
  CLI::App app{"pitchlab: plays, tests and tunes centralized robot-soccer strategies"};
  app.set_version_flag("--version",
                       std::string("pitchlab " PITCHLAB_VERSION "\n") + ClusterVersionText());
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, CommandRunner>> commands;
  auto add = [&](CommandRunner (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRunner run = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(AddMatchCommand);
  add(AddStrategiesCommand);
  add(AddConditionsCommand);
  add(AddReplayCommand);
  add(AddTournamentCommand);
  add(AddTestCommand);
  add(AddTuneCommand);
  add(AddRunCommand);
  add(AddViewCommand);
  add(AddSimuroSotCommand);
  add(AddCheckCommand);
  add(AddVerifyCommand);
  add(AddBenchCommand);
  add(AddScenarioCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // --help, or what was wrong with the arguments
    try {
      FlushStandardOutput();
    } catch (const std::exception& flush) {
      std::cerr << "pitchlab: error: " << flush.what() << "\n";
      return 1;
    }
    return code;
  }
  try {
    int code = 0;
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) {
        code = run();
        break;
      }
    }
    // What a command printed must have reached its reader (a full disk, /dev/full, a
    // closed pipe): else the command failed, whatever it returned.
    FlushStandardOutput();
    return code;
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

// Under mpirun or srun (experiments/run/mpi/cluster.h) rank 0 runs the command and the
// other ranks serve its games; otherwise nothing differs from a plain run.
int RunCli(int argc, char** argv) {
  std::optional<ClusterSession> cluster;
  try {
    cluster.emplace();
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: " << e.what() << "\n";
    return 1;
  }
  if (cluster->rank() > 0) return cluster->Serve();
  return RunCommand(argc, argv);
}

}  // namespace pitchlab
