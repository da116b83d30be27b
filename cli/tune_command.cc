// `pitchlab tune`: tunes a strategy's declared parameters by playing matches
// (experiments/tune/tune.h). Rerun the same command to resume an interrupted run.
#include <charconv>
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "base/number_format.h"
#include "cli/cli_checks.h"
#include "cli/commands.h"
#include "cli/config_command.h"
#include "experiments/config/match_flags.h"
#include "experiments/config/opponent_pool.h"
#include "experiments/tune/tune.h"
#include "experiments/tune/tune_def.h"
#include "experiments/tune/tune_space.h"
#include "strategies/core/params.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

struct TuneOptions {
  ExperimentConfig config;
  std::string tune, fix, start, against;
  std::vector<std::string> algorithm_options;
  ConfigCommandOptions run;
  std::vector<std::string> match;  // --match KEY=VALUE
  bool minutes_given = false;
};

// --against with its @FILE items replaced by the pool files' opponents, in place (read
// from the current directory, as every spec on the command line is).
std::vector<TuneOpponent> AgainstWithPools(const std::string& text) {
  std::vector<TuneOpponent> out;
  for (const TuneOpponent& o : ParseOpponents(text)) {
    if (o.spec.empty() || o.spec[0] != '@') {
      out.push_back(o);
      continue;
    }
    const std::string path = o.spec.substr(1);
    if (path.empty()) {
      throw std::invalid_argument("--against: '@' names no pool file; expected @FILE");
    }
    OpponentPool pool;
    try {
      pool = ReadOpponentPool(path, "");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--against: " + std::string(e.what()));
    }
    for (const PoolOpponent& p : pool.opponents) out.push_back({p.spec, p.weight});
  }
  return out;
}

int RunTuneCommand(TuneOptions& o) {
  ExperimentConfig& c = o.config;
  TuneDef& d = c.tune;
  c.name = "tune";
  c.kind = ExperimentKind::kTune;
  d.tune = ParseTuneList(o.tune, &d.tune_all);
  d.fixed = ParseAssignments(o.fix, "--fix");
  d.start = ParseAssignments(o.start, "--start");
  d.opponents = AgainstWithPools(o.against);
  d.algorithm_options.clear();
  for (const std::string& kv : o.algorithm_options) {
    for (const auto& [k, v] : ParseAssignments(kv, "--algorithm-option"))
      d.algorithm_options[k] = v;
  }
  d.seed = c.seed;
  d.pairs_per_candidate = c.pairs;
  c.match = MatchWithFlags(c.match, o.match, &c.minutes, o.minutes_given);
  d.match = c.match;
  if (o.run.out_dir.empty()) o.run.out_dir = "results/tune/" + ParseSpec(d.strategy).name;
  return RunConfigCommand(c, o.run);
}

// What to tune and against whom.
void AddSubjectOptions(CLI::App* cmd, TuneOptions* o) {
  TuneDef& d = o->config.tune;
  cmd->add_option("--strategy", d.strategy, "Strategy to tune: a registry name, or a spec such as "
                  "plugin(lib=team.so) for a library's own parameters")
      ->capture_default_str();
  cmd->add_option(
         "--tune", o->tune,
         "Parameters to tune: name[=lo:hi],... (bounds narrow the declared range) "
         "or 'all' (every tunable parameter)")
      ->required();
  cmd->add_option("--fix", o->fix, "Fixed values: name=value,... (not tuned)");
  cmd->add_option(
      "--start", o->start,
      "Start point: name=value,... for tuned parameters (others start at their "
      "defaults)");
  cmd->add_option("--against", o->against,
                  "Opponents: spec[:weight][;spec[:weight]...] (weights default to 1); "
                  "an item @FILE adds a pool file's opponents with its weights")
      ->required();
  cmd->add_option("--hall-of-fame", d.hall_of_fame,
                  "Hall of fame: keep up to N of the run's own champions (its changing "
                  "recommendation) as extra opponents; 0 = off")
      ->check(CLI::Range(std::int64_t{0}, kMaxHallOfFame))
      ->capture_default_str();
  cmd->add_option("--hall-of-fame-weight", d.hall_of_fame_weight,
                  "Objective weight of each champion, in (0, 1e+06] (as the config key "
                  "hall_of_fame_weight), beside the opponents' weights")
      ->check(PositiveUpTo(kMaxHallOfFameWeight))
      ->capture_default_str();
  cmd->add_option("--objective", d.objective,
                  "What to maximize: score (points per game), goal_diff (mean goal "
                  "difference per game) or elo")
      ->check(CLI::IsMember({"score", "goal_diff", "elo"}))
      ->capture_default_str();
  cmd->add_option(
         "--algorithm", d.algorithm,
         "Optimizer: cmaes, grid, random, spsa, nlopt_ln_cobyla, nlopt_ln_bobyqa, "
         "nlopt_ln_sbplx, nlopt_ln_neldermead, nlopt_gn_direct_l, nlopt_gn_crs2_lm, "
         "nlopt_gn_isres, nlopt_gn_esch, nlopt_gn_mlsl")
      ->capture_default_str();
  cmd->add_option("--algorithm-option", o->algorithm_options,
                  "Algorithm option key=value (repeatable), e.g. restarts=ipop");
  cmd->add_option("--population", d.population,
                  "Candidates per generation (0 = the algorithm's default)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--step", d.step,
                  "Initial step, as a fraction of every range (CMA-ES sigma0)")
      ->check(FiniteRange(1e-6, 1.0))
      ->capture_default_str();
}

// How the search spends its games.
void AddSearchOptions(CLI::App* cmd, TuneOptions* o) {
  TuneDef& d = o->config.tune;
  cmd->add_option(
         "--budget-games", d.budget_games,
         "Games the search may play (search + re-evaluation; validation is extra)")
      ->required()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
  cmd->add_option("--pairs-per-candidate", o->config.pairs,
                  "Side-swapped pairs of games per opponent for each candidate")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}))
      ->capture_default_str();
  cmd->add_option("--reeval-pairs", d.reeval_pairs,
                  "Pairs per opponent when re-evaluating the incumbent (0 = "
                  "--pairs-per-candidate)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000}))
      ->capture_default_str();
  cmd->add_flag(
      "--racing", d.racing,
      "Race: play a generation's pairs in rounds and stop candidates clearly worse "
      "than the leader");
  cmd->add_option("--race-round-pairs", d.race_round_pairs, "Pairs per racing round")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}))
      ->capture_default_str();
  cmd->add_option("--race-z", d.race_z,
                  "Racing: one-sided z of 'clearly worse' (1.645 = 5%)")
      ->check(FiniteRange(0.0, 10.0))
      ->capture_default_str();
}

}  // namespace

CommandRunner AddTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  o->config.minutes = 5.0;
  o->config.pairs = 4;
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Tune a strategy's parameters by playing paired games against opponents; validate "
      "the "
      "result on fresh seeds. Rerun the same command to resume an interrupted run.");
  AddSubjectOptions(cmd, o.get());
  AddSearchOptions(cmd, o.get());
  TuneDef& d = o->config.tune;
  CLI::Option* minutes =
      cmd->add_option("--minutes", o->config.minutes,
                      "Match length in minutes (two equal halves)")
          ->check(FiniteRange(0.01, 120.0))
          ->capture_default_str();
  AddMatchFlag(cmd, &o->match);
  cmd->add_option("--seed", o->config.seed, "Run seed (every game seed derives from it)")
      ->check(UnsignedDecimal())
      ->capture_default_str();
  cmd->add_option("--threads", o->run.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--out", o->run.out_dir,
                  "Output folder (default results/tune/<strategy>); games.jsonl in it is "
                  "the checkpoint");
  cmd->add_option("--validation-pairs", d.validation_pairs,
                  "Pairs per validation encounter on fresh seeds (0 = no validation, else "
                  "2 or more: an interval needs two pairs)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            std::int64_t v = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
            if (text.empty() || ec != std::errc() || ptr != end || !(v == 0 || (v >= 2 && v <= 1000000))) {
              return "must be 0 (no validation) or a whole number from 2 to 1000000, got '" +
                     text + "'";
            }
            return "";
          },
          "0 or [2 - 1000000]"))
      ->capture_default_str();
  cmd->add_option("--sprt-elo1", d.sprt_elo1,
                  "Validation SPRT of best vs defaults: H1 Elo (H0 is 0)")
      ->check(FiniteRange(0.1, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--json", o->run.json, "Print the tuning summary as JSON instead of the text report");
  cmd->add_flag("--quiet", o->run.quiet, "No progress on stderr");
  return [o, minutes] {
    o->minutes_given = minutes->count() > 0;
    return RunTuneCommand(*o);
  };
}

}  // namespace pitchlab
