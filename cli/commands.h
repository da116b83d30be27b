// The pitchlab command line: one CLI11 app with a subcommand per file in this folder.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace pitchlab {

// Parses argv and runs the chosen subcommand; returns the process exit code.
int RunCli(int argc, char** argv);

// Each subcommand registers its options on `app` and returns the function to run.
using CommandRunner = std::function<int()>;
CommandRunner AddMatchCommand(CLI::App& app);
CommandRunner AddReplayCommand(CLI::App& app);
CommandRunner AddStrategiesCommand(CLI::App& app);
CommandRunner AddTournamentCommand(CLI::App& app);
CommandRunner AddTestCommand(CLI::App& app);
CommandRunner AddTuneCommand(CLI::App& app);
CommandRunner AddRunCommand(CLI::App& app);
CommandRunner AddViewCommand(CLI::App& app);
CommandRunner AddConditionsCommand(CLI::App& app);
CommandRunner AddSimuroSotCommand(CLI::App& app);
CommandRunner AddCheckCommand(CLI::App& app);
CommandRunner AddVerifyCommand(CLI::App& app);
CommandRunner AddBenchCommand(CLI::App& app);
CommandRunner AddScenarioCommand(CLI::App& app);

}  // namespace pitchlab
