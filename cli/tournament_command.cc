// `pitchlab tournament`: round robin or gauntlet between strategy specs, run as an
// experiment of kind tournament (config_command.h).
#include <memory>
#include <sstream>

#include "cli/cli_checks.h"
#include "cli/commands.h"
#include "cli/config_command.h"
#include "experiments/config/match_flags.h"

namespace pitchlab {
namespace {

struct TournamentOptions {
  std::string entrants;
  ExperimentConfig config;
  ConfigCommandOptions run{"results/tournament"};
  std::string keep_replays;
  std::vector<std::string> match;  // --match KEY=VALUE
  bool minutes_given = false;
};

// Splits 'a;b;c' at top-level semicolons (a spec's own text never holds one).
std::vector<std::string> SplitEntrants(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ';')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

int RunTournamentCommand(TournamentOptions& o) {
  ExperimentConfig& c = o.config;
  c.name = "tournament";
  c.kind = ExperimentKind::kTournament;
  c.tournament.entrants = SplitEntrants(o.entrants);
  c.keep_replays = ReplaySelection::Parse(o.keep_replays);
  c.match = MatchWithFlags(c.match, o.match, &c.minutes, o.minutes_given);
  return RunConfigCommand(c, o.run);
}

}  // namespace

CommandRunner AddTournamentCommand(CLI::App& app) {
  auto o = std::make_shared<TournamentOptions>();
  o->config.minutes = 10.0;
  CLI::App* cmd = app.add_subcommand(
      "tournament",
      "Round robin (or gauntlet) between strategies: crosstable, Elo with "
      "intervals, ratings. Rerun the same command to resume an interrupted run.");
  ExperimentConfig& c = o->config;
  cmd->add_option("--entrants", o->entrants, "Strategy specs separated by ';'")->required();
  cmd->add_option("--pairs", c.pairs, "Side-swapped pairs of games per encounter")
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
  cmd->add_flag("--gauntlet", c.tournament.gauntlet,
                "Gauntlet: the first --candidates entrants play every other entrant");
  cmd->add_option("--candidates", c.tournament.candidates, "Candidates in a gauntlet")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--anchor", c.tournament.anchor, "Entrant rated 0 (default: the last one)");
  cmd->add_option("--out", o->run.out_dir, "Output folder (games.jsonl is the checkpoint)")
      ->capture_default_str();
  cmd->add_flag("--json", o->run.json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", o->run.quiet, "No progress on stderr");
  cmd->add_option(
      "--keep-replays", o->keep_replays,
      "Keep the replays of these games in OUT/replays: terms all, none, first:N, "
      "jobs:I,J, goals, own_goals, fouls, disallowed, draws; ',' = or, '+' = and "
      "(e.g. 'own_goals,first:2')");
  return [o, minutes] {
    o->minutes_given = minutes->count() > 0;
    return RunTournamentCommand(*o);
  };
}

}  // namespace pitchlab
