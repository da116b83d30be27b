// `pitchlab test`: an SPRT of a candidate against a baseline on side-swapped pairs, as
// fishtest runs it, run as an experiment of kind sprt (config_command.h): pairs are
// played until the log-likelihood ratio crosses a bound.
#include <memory>

#include "cli/cli_checks.h"
#include "cli/commands.h"
#include "cli/config_command.h"
#include "experiments/config/match_flags.h"

namespace pitchlab {
namespace {

struct TestOptions {
  ExperimentConfig config;
  ConfigCommandOptions run{"results/test"};
  std::string keep_replays;
  std::vector<std::string> match;  // --match KEY=VALUE
  bool minutes_given = false;
};

int RunTest(TestOptions& o) {
  ExperimentConfig& c = o.config;
  c.name = "test";
  c.kind = ExperimentKind::kSprt;
  c.keep_replays = ReplaySelection::Parse(o.keep_replays);
  c.match = MatchWithFlags(c.match, o.match, &c.minutes, o.minutes_given);
  return RunConfigCommand(c, o.run);
}

}  // namespace

CommandRunner AddTestCommand(CLI::App& app) {
  auto o = std::make_shared<TestOptions>();
  ExperimentConfig& c = o->config;
  c.pairs = 2000;
  c.minutes = 10.0;
  SprtSection& s = c.sprt;
  CLI::App* cmd = app.add_subcommand(
      "test",
      "SPRT of a candidate against a baseline on side-swapped pairs (fishtest-style); "
      "rerun the same command to resume");
  cmd->add_option("--candidate", s.candidate, "Candidate strategy spec")->required();
  cmd->add_option("--baseline", s.baseline, "Baseline strategy spec")->required();
  cmd->add_option("--elo0", s.elo0, "Elo under H0")
      ->check(FiniteRange(-1000, 1000))
      ->capture_default_str();
  cmd->add_option("--elo1", s.elo1, "Elo under H1")
      ->check(FiniteRange(-1000, 1000))
      ->capture_default_str();
  cmd->add_option("--alpha", s.alpha, "False-positive rate")
      ->check(FiniteRange(1e-6, 0.5))
      ->capture_default_str();
  cmd->add_option("--beta", s.beta, "False-negative rate")
      ->check(FiniteRange(1e-6, 0.5))
      ->capture_default_str();
  cmd->add_option("--max-pairs", c.pairs, "Stop undecided after this many pairs")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}))
      ->capture_default_str();
  cmd->add_option("--seed", c.seed, "Run seed")->check(UnsignedDecimal())->capture_default_str();
  CLI::Option* minutes =
      cmd->add_option("--minutes", c.minutes, "Match length in minutes")
          ->check(FiniteRange(0.01, 120.0))
          ->capture_default_str();
  AddMatchFlag(cmd, &o->match);
  cmd->add_option("--threads", o->run.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--out", o->run.out_dir, "Output folder (games.jsonl is the checkpoint)")
      ->capture_default_str();
  cmd->add_flag("--json", o->run.json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", o->run.quiet, "No progress on stderr");
  cmd->add_option(
      "--keep-replays", o->keep_replays,
      "Keep the replays of these games in OUT/replays: terms all, none, first:N, "
      "jobs:I,J, goals, own_goals, fouls, disallowed, draws; ',' = or, '+' = and");
  return [o, minutes] {
    o->minutes_given = minutes->count() > 0;
    return RunTest(*o);
  };
}

}  // namespace pitchlab
