// `pitchlab run experiments/NAME.toml`: runs one experiment config and writes
// results/NAME/ (or --out). --pairs and --minutes shrink it for a quick look.
#include <filesystem>
#include <iostream>
#include <memory>

#include "experiments/commands/cli_checks.h"
#include "experiments/commands/commands.h"
#include "experiments/commands/config_command.h"
#include "experiments/config/experiment_config.h"
#include "experiments/kinds/experiment_runner.h"

namespace pitchlab {
namespace {

struct RunCommandOptions {
  std::string config;
  std::string out;
  int threads = 0;
  std::int64_t pairs = 0;
  double minutes = 0.0;
  std::vector<std::string> match;  // --match KEY=VALUE over the config's [match]
  bool quiet = false;
};

int RunRunCommand(const RunCommandOptions& o) {
  ConfigOverrides overrides;
  overrides.pairs = o.pairs;
  overrides.minutes = o.minutes;
  overrides.match = o.match;
  // Everything is validated here, before any game.
  const ExperimentConfig config = LoadExperimentConfig(o.config, overrides);
  RunOptions options;
  options.out_dir = o.out.empty() ? "results/" + config.name : o.out;
  options.threads = o.threads;
  options.progress = !o.quiet;
  const RunOutcome r = RunExperiment(config, options);
  std::cout << r.markdown << "\n";
  std::cout << "report: " << r.out_dir << "/summary.md  (" << r.games_played
            << " games played";
  if (r.games_resumed > 0)
    std::cout << ", " << r.games_resumed << " resumed from games.jsonl";
  std::cout << ")\nfiles:";
  for (const std::string& f : r.files) std::cout << " " << f;
  std::cout << "\n";
  return 0;
}

}  // namespace

CommandRunner AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run an experiment config (TOML; kinds series, tournament, sweep, tune) and write "
      "manifest, data, summary and plots to results/NAME/. Rerun to resume.");
  cmd->add_option("config", o->config,
                  "Experiment config, e.g. experiments/quick_look.toml")
      ->required();
  cmd->add_option("--out", o->out, "Output folder (default: results/<config file stem>)");
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--pairs", o->pairs, "Override the config's pairs (quick look)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}));
  cmd->add_option("--minutes", o->minutes,
                  "Override the config's match minutes (quick look)")
      ->check(FiniteRange(0.01, 120.0));
  AddMatchFlag(cmd, &o->match)
      ->description(
          "Override the config's [match] condition KEY with VALUE (repeatable), e.g. "
          "camera.position_noise=0.002; `pitchlab conditions` lists every key");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  return [o] { return RunRunCommand(*o); };
}

}  // namespace pitchlab
