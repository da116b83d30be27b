// `pitchlab match`: plays a series of games between two specs on the one runner and
// prints statistics. Games come in side-swapped pairs under the seed contract of
// experiments/run/job.h: `--games 2N --seed S` plays the games of `pitchlab tournament
// --entrants 'A;B' --pairs N --seed S`, game for game; an odd count plays the first
// game of the last pair.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/match_config_json.h"
#include "engine/replay.h"
#include "cli/cli_checks.h"
#include "cli/commands.h"
#include "cli/config_command.h"
#include "experiments/config/match_flags.h"
#include "experiments/metrics/team_metrics.h"
#include "experiments/metrics/team_stats_json.h"
#include "experiments/paper/paper_tables.h"
#include "experiments/run/game_run.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/play_game.h"
#include "experiments/tournament/forfeit_log.h"
#include "experiments/tournament/series_summary.h"

namespace pitchlab {
namespace {

struct MatchOptions {
  std::string home, away;
  std::uint64_t seed = 1;
  std::int64_t games = 1;
  double minutes = 10.0;
  int threads = 0;
  std::string replay;
  bool json = false;
  std::vector<std::string> match;  // --match KEY=VALUE
  bool minutes_given = false;
  bool quiet = false;
  bool paper = false;
  std::string keep_replays;
  std::string replay_dir = "results/replays";
  std::string out;  // "" = no files: nothing written, nothing resumed
};

// The defaults, --minutes and the --match flags (a half_duration flag sets o.minutes).
MatchConfig MatchConditions(MatchOptions& o) {
  return MatchWithFlags(MatchConfig{}, o.match, &o.minutes, o.minutes_given);
}

nlohmann::ordered_json RunHeader(const MatchOptions& o, const std::vector<EntrantPtr>& e,
                                 const MatchConfig& config) {
  nlohmann::ordered_json run;
  run["kind"] = "match";
  run["entrants"] = {o.home, o.away};
  run["resolved"] = {e[0]->def->resolved, e[1]->def->resolved};
  run["games"] = o.games;
  run["seed"] = o.seed;
  run["match"] = nlohmann::ordered_json::parse(MatchConfigJson(config));
  return run;
}

// The games' lines and every game's statistics from A's side ([0] = the --home spec).
struct Series {
  std::vector<nlohmann::ordered_json> lines;
  std::vector<GameStats> stats;
  ForfeitLog forfeits;  // entrant 0 = the --home spec (A), 1 = B
};

void PrintText(const MatchOptions& o, const Series& series, const SeriesSummary& summary,
               const std::optional<std::vector<PaperRow>>& paper, std::int64_t kept) {
  std::cout << fmt::format(
      "{} vs {}: {} game(s) of {} min, seed {} (side-swapped pairs: {} at home in even "
      "games)\n",
      o.home, o.away, o.games, o.minutes, o.seed, o.home);
  std::cout << SeriesTable(summary, o.home, o.away);
  if (paper) {
    std::cout << fmt::format("\nThe paper's Tables 2-4 (10 games of 5 min) beside ours ({} games):\n",
                             o.games)
              << PaperTableText(*paper, o.home + " (ours)", o.away + " (ours)");
  }
  if (o.games == 1) std::cout << "match hash " << series.lines.front()["hash"].get<std::string>() << "\n";
  if (!series.forfeits.empty()) std::cout << series.forfeits.Text({o.home, o.away});
  if (!o.replay.empty()) {
    std::cout
        << (series.lines.front().contains("forfeit")
                ? "game 1 was forfeited: no replay written (a forfeited game is not "
                  "played again)\n"
                : "replay of game 1 written to " + o.replay + "\n");
  }
  if (kept > 0) {
    std::cout << fmt::format("replays of {} game(s) selected by '{}' written to "
                             "{}/job-<game index from 0>.pitchreplay\n",
                             kept, o.keep_replays, o.replay_dir);
  }
}

void PrintJson(const MatchOptions& o, const MatchConfig& config, const Series& series,
               const SeriesSummary& summary,
               const std::optional<std::vector<PaperRow>>& paper) {
  nlohmann::ordered_json out;
  out["home"] = o.home;
  out["away"] = o.away;
  out["minutes"] = o.minutes;
  out["stats_definitions"] = StatsDefinitionsJson(config.stats);
  nlohmann::ordered_json games = nlohmann::ordered_json::array();
  for (const nlohmann::ordered_json& line : series.lines) {
    nlohmann::ordered_json g;
    g["job"] = line["job"];
    g["side"] = line["side"];
    g["home"] = line["home"];
    g["away"] = line["away"];
    g["seed"] = line["seed"];
    g["score"] = line["score"];
    g["stats"] = line["stats"];
    g["hash"] = line["hash"];
    if (line.contains("forfeit")) g["forfeit"] = line["forfeit"];
    games.push_back(g);
  }
  out["games"] = games;
  out["summary"] = SummaryJson(summary);
  if (!series.forfeits.empty()) out["forfeits"] = series.forfeits.Json({o.home, o.away});
  if (paper) out["paper_comparison"] = PaperTableJson(*paper);
  std::cout << out.dump(2) << "\n";
}

int RunMatch(MatchOptions& o) {
  const auto config = std::make_shared<const MatchConfig>(MatchConditions(o));
  const std::vector<EntrantPtr> entrants = MakeEntrants({o.home, o.away});
  const Schedule schedule(entrants, RoundRobin(2), (o.games + 1) / 2, o.seed, config);
  GameRunOptions options;
  options.out_dir = o.out;
  options.replay_dir = o.replay_dir;
  options.keep_replays = ReplaySelection::Parse(o.keep_replays);
  options.threads = o.threads;
  GameRun run(RunHeader(o, entrants, *config), options);
  Progress progress("match", o.games - std::min(run.stored(), o.games), !o.quiet && o.games > 1);
  run.ShowProgress(&progress);
  Series series;
  run.Play(schedule, 0, o.games, [&](const Job& job, const nlohmann::ordered_json& line) {
    series.lines.push_back(line);
    series.forfeits.Add(job, line, job.side, 1 - job.side);
    const auto& stats = line.at("stats");
    series.stats.push_back({TeamStatsFromJson(stats.at(job.side == 0 ? "home" : "away")),
                            TeamStatsFromJson(stats.at(job.side == 0 ? "away" : "home"))});
    return true;
  });
  progress.Finish();
  if (!o.replay.empty() && !series.lines.front().contains("forfeit")) {
    WriteReplay(RecordGame(schedule.At(0), GameHash(series.lines.front())), o.replay,
                WriteTarget::kAlsoDevice);
  }
  const SeriesSummary summary = Summarize(series.stats);
  std::optional<std::vector<PaperRow>> paper;  // the paper's Tables 2-4 beside ours
  if (o.paper || IsPaperPairing(o.home, o.away)) paper = PaperRowsOfGames(series.stats);
  if (o.json) {
    PrintJson(o, *config, series, summary, paper);
  } else {
    PrintText(o, series, summary, paper, run.replays_selected());
  }
  return 0;
}

}  // namespace

CommandRunner AddMatchCommand(CLI::App& app) {
  auto o = std::make_shared<MatchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "match",
      "Play side-swapped pairs of games between two strategies and print per-team "
      "statistics (mean ± sd over games); the games of a two-entrant tournament");
  cmd->add_option("--home", o->home,
                  "Spec of team A, at home in the first game of each pair, e.g. 'chaser' "
                  "or 'principle(k1=0.8)'")
      ->required();
  cmd->add_option("--away", o->away, "Spec of team B, at home in the second game")
      ->required();
  cmd->add_option("--seed", o->seed,
                  "Run seed; games 2k and 2k+1 (a pair) play with seed hash(seed, k)")
      ->check(UnsignedDecimal())
      ->capture_default_str();
  cmd->add_option("--games", o->games, "Number of games (2N = N side-swapped pairs)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}))
      ->capture_default_str();
  CLI::Option* minutes =
      cmd->add_option("--minutes", o->minutes, "Match length in minutes (two halves)")
          ->check(FiniteRange(0.01, 120.0))
          ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--replay", o->replay, "Write the first game's replay to this file");
  cmd->add_flag("--json", o->json, "Print one JSON object (games, summary) instead of a table");
  AddMatchFlag(cmd, &o->match);
  cmd->add_flag("--quiet", o->quiet, "No progress on stderr");
  cmd->add_option("--keep-replays", o->keep_replays,
                  "Keep the replays of these games (index from 0) in --replay-dir: terms all, "
                  "none, first:N, jobs:I,J, goals, own_goals, fouls, disallowed, draws; "
                  "',' = or, '+' = and");
  cmd->add_option("--replay-dir", o->replay_dir, "Folder of the replays --keep-replays keeps")
      ->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Also write the games to OUT/games.jsonl (then a rerun resumes)");
  cmd->add_flag("--paper", o->paper,
                "Print the paper's Tables 2-4 beside ours (automatic for principle vs "
                "simurosot_default)");
  return [o, minutes] {
    o->minutes_given = minutes->count() > 0;
    return RunMatch(*o);
  };
}

}  // namespace pitchlab
