// `pitchlab run experiments/NAME.toml`: runs one experiment config and writes
// results/NAME/ (or --out). --pairs and --minutes shrink it for a quick look (what a kind
// sizes by pairs too); --set KEY=VALUE and --seed N override any key of the file;
// --dry-run checks it and prints the resolved config; --keys lists every key.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "base/parse_number.h"
#include "base/suggest.h"
#include "base/text_file.h"
#include "cli/commands.h"
#include "cli/run_report.h"
#include "cli/shared_flags.h"
#include "experiments/config/key_table.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/kinds/kinds_doc.h"
#include "experiments/kinds/seeds_summary.h"
#include "experiments/report/manifest.h"

namespace pitchlab {
namespace {

struct RunCommandOptions {
  std::string config;
  std::string out;
  int threads = 0;
  std::int64_t pairs = 0;
  std::string minutes;
  std::vector<std::string> match;  // --match KEY=VALUE over the config's [match]
  std::vector<std::string> set;    // --set KEY=VALUE over any key of the config
  std::string seed;                // --seed N (as --set seed=N)
  std::vector<std::string> seeds;  // --seeds 1,2,3: one run per seed
  bool quiet = false;
  bool json = false;
  bool dry_run = false;
  std::string keys;  // --keys [KIND]
  bool keys_given = false;
  bool markdown = false;
};

void PrintOutcome(const RunOutcome& r, const ExperimentConfig& config, bool json) {
  if (json) {
    std::cout << r.summary[config.kind_name()].dump(2) << "\n";
    return;
  }
  std::cout << r.markdown << "\n" << RunReportLines(r);
}

// The seeds of --seeds (each occurrence split at ','), in order: an empty item, a seed
// that is no whole number in [0, kMaxRunSeed] or one given twice is refused, naming it.
std::vector<std::string> SeedList(const std::vector<std::string>& texts) {
  std::vector<std::string> seeds;
  for (const std::string& text : texts) {
    std::size_t start = 0, index = 0;
    for (;;) {
      const std::size_t end = text.find(',', start);
      std::string item =
          text.substr(start, end == std::string::npos ? std::string::npos : end - start);
      const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
      item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
      if (item.empty()) {
        throw std::invalid_argument("--seeds: " + EmptyItem(text, index, "seeds", ','));
      }
      const std::optional<std::uint64_t> v = ParseUint64(item);
      if (!v || *v > kMaxRunSeed) {
        throw std::invalid_argument("--seeds: seed '" + item +
                                    "' must be a whole number from 0 to " +
                                    std::to_string(kMaxRunSeed));
      }
      const std::string seed = std::to_string(*v);
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
        throw std::invalid_argument("--seeds: seed " + seed + " is given twice");
      }
      seeds.push_back(seed);
      if (end == std::string::npos) break;
      start = end + 1;
      ++index;
    }
  }
  return seeds;
}

// --seeds: one run per seed into OUT/seed-N, then OUT/seeds.md and seeds.json.
int RunSeeds(const RunCommandOptions& o, const ConfigOverrides& base) {
  // Every seed's config is checked before any game.
  const std::vector<std::string> seeds = SeedList(o.seeds);
  std::vector<ExperimentConfig> configs;
  for (const std::string& seed : seeds) {
    ConfigOverrides overrides = base;
    overrides.set.push_back("seed=" + seed);
    configs.push_back(LoadExperimentConfig(o.config, overrides));
    configs.back().command = Invocation();
  }
  if (o.dry_run) {  // each seed's resolved config, and no game
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const ExperimentConfig& config : configs) {
      const nlohmann::ordered_json resolved = ResolvedConfigJson(config);
      all.push_back({{"seed", config.seed},
                     {"config_hash", ConfigHash(resolved)},
                     {"resolved", resolved}});
    }
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  const std::string out = o.out.empty() ? "results/" + configs.front().name : o.out;
  std::vector<SeedRun> runs;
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
    if (run.outcome.games_resumed > 0)
      std::cout << ", " << run.outcome.games_resumed << " resumed";
    std::cout << ")\n";
    runs.push_back(std::move(run));
  }
  const auto [json, md] = SeedsSummary(configs.front().name, *configs.front().kind, runs);
  WriteFileAtomically(out + "/seeds.json", json.dump(2) + "\n");
  WriteFileAtomically(out + "/seeds.md", md);
  std::cout << "\n"
            << md << "\ncombined: " << out << "/seeds.md, " << out << "/seeds.json\n";
  return 0;
}

int PrintKeys(const RunCommandOptions& o) {
  if (o.markdown) {
    std::cout << ConfigKeysMarkdown();
    return 0;
  }
  if (o.keys.empty()) {
    std::cout << KindKeysText(nullptr);
    return 0;
  }
  const Kind* kind = FindKind(o.keys);
  if (kind == nullptr) {
    throw std::invalid_argument("--keys: unknown kind '" + o.keys + "' (one of " +
                                JoinNames(KindNames()) + ")");
  }
  std::cout << KindKeysText(kind);
  return 0;
}

int RunRunCommand(const RunCommandOptions& o) {
  if (o.keys_given || o.markdown) return PrintKeys(o);
  if (o.config.empty()) {
    throw std::invalid_argument(
        "run: give an experiment config, e.g. "
        "experiments/quick_look.toml (or --keys to list every key)");
  }
  ConfigOverrides overrides;
  overrides.pairs = o.pairs;
  overrides.minutes =
      o.minutes.empty() ? 0.0 : ParseDoubleOrThrow(o.minutes, "--minutes");
  overrides.match = o.match;
  overrides.set = o.set;
  if (!o.seed.empty()) overrides.set.push_back("seed=" + o.seed);
  if (!o.seeds.empty()) return RunSeeds(o, overrides);
  // Everything is validated here, before any game.
  ExperimentConfig config = LoadExperimentConfig(o.config, overrides);
  config.command = Invocation();  // the manifest's: every flag as given
  if (o.dry_run) {
    const nlohmann::ordered_json resolved = ResolvedConfigJson(config);
    nlohmann::ordered_json j = {{"config_hash", ConfigHash(resolved)},
                                {"resolved", resolved}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  RunOptions options;
  options.out_dir = o.out.empty() ? "results/" + config.name : o.out;
  options.threads = o.threads;
  options.progress = !o.quiet;
  PrintOutcome(RunExperiment(config, options), config, o.json);
  return 0;
}

std::string KindsFooter() {
  std::string out =
      "\nKinds (kind = \"...\" in a config; `--keys KIND` lists its keys):\n";
  for (const Kind* k : Kinds()) {
    out += "  " + std::string(k->name()) + ": " + std::string(k->summary()) + "\n";
  }
  return out;
}

CommandRunner AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run an experiment config (TOML; every kind: " + JoinNames(KindNames()) +
          ") and write manifest, data, summary and plots to results/NAME/. Rerun to "
          "resume.");
  cmd->footer(KindsFooter());
  cmd->add_option("config", o->config,
                  "Experiment config, e.g. experiments/quick_look.toml");
  AddOutFlag(cmd, &o->out, "Output folder (default: results/<config file stem>)");
  AddThreadsFlag(cmd, &o->threads);
  cmd->add_option(
         "--pairs", o->pairs,
         "Override the config's pairs (quick look); a tuning run's budget_games, "
         "reeval_pairs and validation_pairs shrink by the same factor")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}));
  AddMinutesFlag(cmd, &o->minutes, "Override the config's match minutes (quick look)");
  AddMatchFlag(cmd, &o->match)
      ->description(
          "Override the config's [match] condition KEY with VALUE (repeatable), e.g. "
          "camera.position_noise=0.002; `pitchlab conditions` lists every key");
  AddSetFlag(cmd, &o->set);
  CLI::Option* seed =
      AddSeedFlag(cmd, &o->seed, "Override the config's run seed (as --set seed=N)");
  CLI::Option* seeds =
      cmd->add_option("--seeds", o->seeds,
                      "Run once per seed (comma-separated), each into OUT/seed-N, with "
                      "OUT/seeds.md and seeds.json side by side")
          ->type_name("SEED,SEED...")
          ->allow_extra_args(false);
  seeds->excludes(seed);
  AddQuietFlag(cmd, &o->quiet);
  AddJsonFlag(cmd, &o->json,
              "Print the kind's summary as one JSON object instead of summary.md");
  cmd->add_flag(
      "--dry-run", o->dry_run,
      "Check the config (every key, every spec) and print its resolved form and "
      "hash; play nothing, write nothing");
  cmd->add_option("--keys", o->keys,
                  "List every config key (of KIND, or of every kind): type, default, "
                  "range, meaning; no config needed")
      ->expected(0, 1)
      ->each([o](const std::string&) { o->keys_given = true; })
      ->type_name("[KIND]");
  cmd->add_flag("--markdown", o->markdown,
                "With --keys: print the reference page of every key (docs/config.md)");
  return [o, cmd] {
    o->keys_given = o->keys_given || cmd->get_option("--keys")->count() > 0;
    return RunRunCommand(*o);
  };
}

PITCHLAB_REGISTER_COMMAND("run", 0, AddRunCommand);

}  // namespace
}  // namespace pitchlab
