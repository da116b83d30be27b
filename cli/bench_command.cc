// `pitchlab bench`: the build's signature and speed (experiments/bench/bench_suite.h).
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/shared_flags.h"
#include "experiments/bench/bench_report.h"

namespace pitchlab {

CommandRunner AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Play a fixed set of games on one thread: print the build's signature (the hash of "
      "their hashes) and the speed per pairing as a ratio to a Box2D-only floor measured "
      "in the same run");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--reps", o->reps, "Repetitions; medians are printed")
      ->check(CLI::Range(1, 100));
  cmd->add_option(
         "--minutes", o->minutes,
         "Match length in minutes (the signature and the reference floor hash are "
         "for 5)")
      ->check(FiniteRange(0.01, 60.0));
  cmd->add_flag(
      "--scaling", o->scaling,
      "Also play twice as many games through the batch runner on 1 and 2 threads "
      "and print the speed-up");
  AddJsonFlag(cmd, &o->json);
  return [o] { return RunBench(*o, std::cout, std::cerr); };
}

namespace {
PITCHLAB_REGISTER_COMMAND("bench", 90, AddBenchCommand);
}  // namespace

}  // namespace pitchlab
