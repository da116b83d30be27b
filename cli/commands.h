// The pitchlab command line: one CLI11 app with a subcommand per file in this folder,
// each registering itself (PITCHLAB_REGISTER_COMMAND), and a shortcut command per
// experiment kind that declares one (kind_commands.cc). The flags commands share are
// defined once (shared_flags.h).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace pitchlab {

// Parses argv and runs the chosen subcommand; returns the process exit code.
int RunCli(int argc, char** argv);

// Each subcommand adds itself and its options to `app` and returns what runs it.
using CommandRunner = std::function<int()>;
using CommandAdder = CommandRunner (*)(CLI::App& app);

// Registers a command; `rank` orders `pitchlab --help` (lower first; ties by name).
bool RegisterCommand(const char* name, int rank, CommandAdder add);
// The shortcut commands of the experiment kinds (kind_commands.cc): name -> runner.
void AddKindCommands(CLI::App& app,
                     std::vector<std::pair<CLI::App*, CommandRunner>>* commands);

// The command line pitchlab was started with, every argument as given, shell-quoted
// (for manifests: it runs again as it is).
const std::string& Invocation();
void SetInvocation(int argc, char** argv);
// The same without the flags that change no result (kNoResultFlags, shared_flags.h:
// --out, --threads, --replay-dir, --quiet, --json), each with its value: what a
// summary quotes, the same for two runs that differ only in where and how they ran.
std::string ResultInvocation();

#define PITCHLAB_REGISTER_COMMAND(name, rank, adder)      \
  [[maybe_unused]] static const bool kCommandRegistered = \
      ::pitchlab::RegisterCommand(name, rank, adder)

}  // namespace pitchlab
