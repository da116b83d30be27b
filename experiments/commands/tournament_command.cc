// `pitchlab tournament`: round robin or gauntlet between strategy specs.
#include <iostream>
#include <memory>
#include <sstream>

#include "experiments/commands/commands.h"
#include "experiments/tournament/tournament.h"

namespace pitchlab {
namespace {

struct TournamentOptions {
  std::string entrants;
  TournamentDef def;
  double minutes = 10.0;
  bool json = false;
  bool quiet = false;
  std::string keep_replays;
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
  o.def.entrants = SplitEntrants(o.entrants);
  o.def.match.half_duration = o.minutes * 30.0;
  o.def.progress = !o.quiet;
  o.def.keep_replays = ReplaySelection::Parse(o.keep_replays);
  const TournamentResult r = RunTournament(o.def);
  if (o.json) {
    std::cout << r.summary.dump(2) << "\n";
  } else {
    std::cout << TournamentTable(r);
    if (!o.def.out_dir.empty()) {
      std::cout << "\nfiles: " << o.def.out_dir
                << "/{games.jsonl, summary.json, crosstable.csv}";
      if (r.games_resumed > 0)
        std::cout << " (resumed: " << r.games_resumed << " games were already played)";
      std::cout << "\n";
      if (r.replays_kept > 0) {
        std::cout << "replays: " << r.replays_kept << " game(s) selected by '"
                  << o.def.keep_replays.text() << "', in " << o.def.out_dir
                  << "/replays/job-<index>.pitchreplay\n";
      }
    }
  }
  return 0;
}

}  // namespace

CommandRunner AddTournamentCommand(CLI::App& app) {
  auto o = std::make_shared<TournamentOptions>();
  o->def.out_dir = "results/tournament";
  CLI::App* cmd = app.add_subcommand(
      "tournament",
      "Round robin (or gauntlet) between strategies: crosstable, Elo with "
      "intervals, ratings. Rerun the same command to resume an interrupted run.");
  cmd->add_option("--entrants", o->entrants, "Strategy specs separated by ';'")
      ->required();
  cmd->add_option("--pairs", o->def.pairs, "Side-swapped pairs of games per encounter")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{10000000}))
      ->capture_default_str();
  cmd->add_option("--seed", o->def.seed, "Run seed")->capture_default_str();
  cmd->add_option("--minutes", o->minutes, "Match length in minutes")
      ->check(CLI::Range(0.01, 120.0))
      ->capture_default_str();
  cmd->add_option("--threads", o->def.threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--gauntlet", o->def.gauntlet,
                "Gauntlet: the first --candidates entrants play every other entrant");
  cmd->add_option("--candidates", o->def.candidates, "Candidates in a gauntlet")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--anchor", o->def.anchor, "Entrant rated 0 (default: the last one)");
  cmd->add_option("--out", o->def.out_dir,
                  "Output folder (games.jsonl is the checkpoint)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_option(
      "--keep-replays", o->keep_replays,
      "Keep the replays of these games in OUT/replays: terms all, none, first:N, "
      "jobs:I,J, goals, own_goals, fouls, disallowed, draws; ',' = or, '+' = and "
      "(e.g. 'own_goals,first:2')");
  return [o] { return RunTournamentCommand(*o); };
}

}  // namespace pitchlab
