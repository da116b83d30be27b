// What `tournament`, `test` and `tune` share: each builds an experiment config from its
// flags and runs it like `pitchlab run` does (experiments/kinds/experiment_runner.h),
// so its folder holds the same files (manifest, games.jsonl, summary.json, summary.md,
// the kind's files) and resumes the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "experiments/config/experiment_config.h"

namespace pitchlab {

// The command line pitchlab was started with, shell-quoted (for manifests).
const std::string& Invocation();
void SetInvocation(int argc, char** argv);

struct ConfigCommandOptions {
  std::string out_dir;
  int threads = 0;
  bool quiet = false;  // no progress on stderr
  bool json = false;   // print the kind's summary as JSON instead of its text report
};

// Adds the repeatable `--match KEY=VALUE` (experiments/config/match_flags.h) to `cmd`,
// each occurrence one assignment appended to `*flags`.
CLI::Option* AddMatchFlag(CLI::App* cmd, std::vector<std::string>* flags);

// Runs `config` (its `command` set to Invocation()) into options.out_dir and prints its
// report and the files written. Returns the exit code.
int RunConfigCommand(ExperimentConfig config, const ConfigCommandOptions& options);

}  // namespace pitchlab
