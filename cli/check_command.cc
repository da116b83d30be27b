// `pitchlab check --strategy SPEC`: conformance checks and a short match report
// (experiments/check/strategy_check.h). Exit 1 when a check fails.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "experiments/check/strategy_check.h"

namespace pitchlab {

CommandRunner AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Check a strategy as the built-in teams are checked (finite, bounded, "
      "labelled, reproducible) and report what looks wrong in a few games");
  cmd->add_option("--strategy", o->spec, "The spec to check, e.g. plugin(lib=team.so)")
      ->required();
  cmd->add_option("--games", o->games, "Games (alternately at home and away)")
      ->check(WholeRange(1, 1000))
      ->capture_default_str();
  AddMinutesFlag(cmd, &o->minutes);
  cmd->add_option("--opponent", o->opponent, "The opponent's spec")
      ->capture_default_str();
  cmd->add_option("--reference", o->reference,
                  "The built-in team the match report compares with")
      ->capture_default_str();
  AddSeedFlag(cmd, &o->seed,
              "Run seed: the games are those of `pitchlab match` with this seed");
  return [o] {
    const CheckReport r = CheckStrategy(*o);
    std::cout << r.text;
    return r.failures.empty() ? 0 : 1;
  };
}

namespace {
PITCHLAB_REGISTER_COMMAND("check", 10, AddCheckCommand);
}  // namespace

}  // namespace pitchlab
