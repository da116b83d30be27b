// `pitchlab run experiments/NAME.toml`: runs one experiment config and writes
// results/NAME/ (or --out). --pairs and --minutes shrink it for a quick look (the
// tuning budgets too); --set KEY=VALUE and --seed N override any key of the file.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/cli_checks.h"
#include "cli/commands.h"
#include "cli/config_command.h"
#include "experiments/config/experiment_config.h"
#include "base/text_file.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/kinds/seeds_summary.h"

namespace pitchlab {
namespace {

struct RunCommandOptions {
  std::string config;
  std::string out;
  int threads = 0;
  std::int64_t pairs = 0;
  double minutes = 0.0;
  std::vector<std::string> match;  // --match KEY=VALUE over the config's [match]
  std::vector<std::string> set;    // --set KEY=VALUE over any key of the config
  std::string seed;                // --seed N (as --set seed=N)
  std::vector<std::string> seeds;  // --seeds 1,2,3: one run per seed
  bool quiet = false;
};

void PrintOutcome(const RunOutcome& r) {
  std::cout << r.markdown << "\n";
  std::cout << "report: " << r.out_dir << "/summary.md  (" << r.games_played
            << " games played";
  if (r.games_resumed > 0)
    std::cout << ", " << r.games_resumed << " resumed from games.jsonl";
  std::cout << ")\nfiles:";
  for (const std::string& f : r.files) std::cout << " " << f;
  std::cout << "\n";
}

// --seeds: one run per seed into OUT/seed-N, then OUT/seeds.md and seeds.json.
int RunSeeds(const RunCommandOptions& o, const ConfigOverrides& base) {
  std::vector<SeedRun> runs;
  std::string out, name, kind;
  // Every seed's config is checked before any game.
  std::vector<ExperimentConfig> configs;
  for (const std::string& seed : o.seeds) {
    if (std::count(o.seeds.begin(), o.seeds.end(), seed) > 1) {
      throw std::invalid_argument("--seeds: seed " + seed + " is given twice");
    }
    ConfigOverrides overrides = base;
    overrides.set.push_back("seed=" + seed);
    configs.push_back(LoadExperimentConfig(o.config, overrides));
  }
  out = o.out.empty() ? "results/" + configs.front().name : o.out;
  name = configs.front().name;
  kind = ExperimentKindName(configs.front().kind);
  for (const ExperimentConfig& config : configs) {
    SeedRun run;
    run.seed = config.seed;
    run.folder = "seed-" + std::to_string(config.seed);
    RunOptions options;
    options.out_dir = out + "/" + run.folder;
    options.threads = o.threads;
    options.progress = !o.quiet;
    run.outcome = RunExperiment(config, options);
    std::cout << "seed " << config.seed << ": report " << run.outcome.out_dir
              << "/summary.md (" << run.outcome.games_played << " games played";
    if (run.outcome.games_resumed > 0) std::cout << ", " << run.outcome.games_resumed << " resumed";
    std::cout << ")\n";
    runs.push_back(std::move(run));
  }
  const auto [json, md] = SeedsSummary(name, kind, runs);
  WriteFileAtomically(out + "/seeds.json", json.dump(2) + "\n");
  WriteFileAtomically(out + "/seeds.md", md);
  std::cout << "\n" << md << "\ncombined: " << out << "/seeds.md, " << out << "/seeds.json\n";
  return 0;
}

int RunRunCommand(const RunCommandOptions& o) {
  ConfigOverrides overrides;
  overrides.pairs = o.pairs;
  overrides.minutes = o.minutes;
  overrides.match = o.match;
  overrides.set = o.set;
  if (!o.seed.empty()) overrides.set.push_back("seed=" + o.seed);
  if (!o.seeds.empty()) return RunSeeds(o, overrides);
  // Everything is validated here, before any game.
  const ExperimentConfig config = LoadExperimentConfig(o.config, overrides);
  RunOptions options;
  options.out_dir = o.out.empty() ? "results/" + config.name : o.out;
  options.threads = o.threads;
  options.progress = !o.quiet;
  PrintOutcome(RunExperiment(config, options));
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
  cmd->add_option("--pairs", o->pairs,
                  "Override the config's pairs (quick look); a tuning run's budget_games, "
                  "reeval_pairs and validation_pairs shrink by the same factor")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}));
  cmd->add_option("--minutes", o->minutes,
                  "Override the config's match minutes (quick look)")
      ->check(FiniteRange(0.01, 120.0));
  AddMatchFlag(cmd, &o->match)
      ->description(
          "Override the config's [match] condition KEY with VALUE (repeatable), e.g. "
          "camera.position_noise=0.002; `pitchlab conditions` lists every key");
  cmd->add_option("--set", o->set,
                  "Override any config KEY (dotted, e.g. tune.budget_games=200, "
                  "tournament.entrants='[\"chaser\", \"wall\"]') with a TOML VALUE "
                  "(repeatable); checked as the file's keys are, a path in it read from the "
                  "config's folder")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--seed", o->seed, "Override the config's run seed (as --set seed=N)")
      ->check(UnsignedDecimal());
  CLI::Option* seeds =
      cmd->add_option("--seeds", o->seeds,
                      "Run once per seed (comma-separated), each into OUT/seed-N, with "
                      "OUT/seeds.md and seeds.json side by side")
          ->delimiter(',')
          ->allow_extra_args(false)
          ->check(UnsignedDecimal());
  seeds->excludes(cmd->get_option("--seed"));
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  return [o] { return RunRunCommand(*o); };
}

}  // namespace pitchlab
