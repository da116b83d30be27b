#include <iostream>
#include <stdexcept>

#include "experiments/commands/commands.h"
#include "experiments/commands/config_command.h"

namespace pitchlab {

int RunCli(int argc, char** argv) {
  SetInvocation(argc, argv);
  CLI::App app{"pitchlab: plays, tests and tunes centralized robot-soccer strategies"};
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "pitchlab: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace pitchlab
