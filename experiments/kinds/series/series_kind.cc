// kind = "series": one home spec against one away spec, `pairs` side-swapped pairs (or
// the first `games` games of them). Its shortcut is `pitchlab match`: it writes nothing
// without --out, and prints the games' table (series_console.h).
#include <fmt/format.h>

#include <optional>

#include "base/parse_number.h"
#include "base/paths.h"
#include "engine/match_config_json.h"
#include "engine/replay.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/kinds/seeds_tables.h"
#include "experiments/kinds/series/series_console.h"
#include "experiments/paper/fidelity.h"
#include "experiments/paper/paper_tables.h"
#include "experiments/report/markdown.h"
#include "experiments/run/game_run.h"
#include "experiments/run/play_game.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/tournament/encounter_stats.h"
#include "strategies/core/display_name.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

std::string StatsTable(const nlohmann::ordered_json& enc, const std::string& a,
                       const std::string& b) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"score (points per game)", WithIntervalOf(enc, "score"), ""});
  rows.push_back({"Elo (pairs)", WithIntervalOf(enc, "elo"), ""});
  rows.push_back({"goal difference per game", WithIntervalOf(enc, "goal_diff"), ""});
  const auto& sa = enc["stats"]["a"];
  const auto& sb = enc["stats"]["b"];
  for (const auto& [name, m] : sa.items()) {
    rows.push_back(
        {name, WithInterval(m), sb.contains(name) ? WithInterval(sb[name]) : ""});
  }
  for (const auto& [name, m] : sb.items()) {
    if (!sa.contains(name)) rows.push_back({name, "", WithInterval(m)});
  }
  return MarkdownTable({"per game (mean [95% CI])", a, b}, rows);
}

std::string Record(const nlohmann::ordered_json& enc) {
  return fmt::format("{} games: {} wins, {} draws, {} losses for the home spec",
                     enc["games"].get<std::int64_t>(), enc["wins"].get<std::int64_t>(),
                     enc["draws"].get<std::int64_t>(), enc["losses"].get<std::int64_t>());
}

// The games' statistics from the home spec's side, for the console report.
GameStats StatsOf(const Job& job, const nlohmann::ordered_json& line) {
  const auto& stats = line.at("stats");
  return {TeamStatsFromJson(stats.at(job.side == 0 ? "home" : "away")),
          TeamStatsFromJson(stats.at(job.side == 0 ? "away" : "home"))};
}

class SeriesKind final : public KindOf<SeriesSection> {
 public:
  std::string_view name() const override { return "series"; }
  std::string_view summary() const override {
    return "one home spec against one away spec, `pairs` side-swapped pairs: every "
           "statistic with its interval, the paper's tables beside ours on request";
  }
  // The header RunSection writes: its two entrants, its pairs, or its first "games".
  std::optional<StreamSchedule> StreamScheduleOf(
      const nlohmann::ordered_json& run, const nlohmann::ordered_json*) const override {
    if (!run.is_object() || run.value("kind", "") != "series") return std::nullopt;
    StreamSchedule s = StreamScheduleBase(run);
    s.encounters = RoundRobin(2);
    if (run.contains("games")) s.games = run.at("games").get<std::int64_t>();
    return s;
  }
  nlohmann::ordered_json SeedsHeadline(const nlohmann::ordered_json& s) const override {
    return EncounterHeadline(s.value("all", nlohmann::ordered_json::object()));
  }
  std::string SeedsTable(const std::vector<SeedHeadline>& runs) const override {
    return EncounterSeedsTable(runs);
  }
  const KindShortcut* shortcut() const override {
    static const KindShortcut s = [] {
      KindShortcut k;
      k.command = "match";
      k.description =
          "Play side-swapped pairs of games between two strategies and print per-team "
          "statistics (mean ± sd over games); the games of a two-entrant tournament";
      k.config_name = "match";
      k.pairs = 1;
      k.pairs_flag = "";  // --games says how many
      k.flag_defaults = {{"--games", "1"}};
      return k;
    }();
    return &s;
  }

 protected:
  const KeyTable<SeriesSection>& keys() const override;
  void Check(const TomlSection& s, const SectionReading& r,
             SeriesSection& w) const override {
    const std::int64_t pairs = r.config.pairs;
    if (w.prefix_pairs > pairs)
      w.prefix_pairs = pairs;  // a shrunk run keeps a valid prefix
    if (w.games > 2 * pairs) {
      throw std::invalid_argument(s.At("games") +
                                  fmt::format("must be at most 2 * pairs = {} (the games "
                                              "of {} side-swapped pairs), got {}",
                                              2 * pairs, pairs, w.games));
    }
  }
  std::vector<std::string> SpecsOf(const SeriesSection& s) const override {
    return {s.home, s.away};
  }
  KindOutput RunSection(const SeriesSection& s, const RunContext& c) const override;
};

const KeyTable<SeriesSection>& SeriesKind::keys() const {
  static const KeyTable<SeriesSection> t = [] {
    KeyTable<SeriesSection> k;
    k.Spec(
         "home", &SeriesSection::home,
         "the home team's strategy spec (team A: at home in the first game of each pair)")
        .FlagRequired();
    k.Spec("away", &SeriesSection::away,
           "the away team's strategy spec (team B: at home in the second game)")
        .FlagRequired();
    k.Integer("prefix_pairs", &SeriesSection::prefix_pairs, std::int64_t{0}, 0, kMaxPairs,
              "also summarize the first prefix_pairs pairs on their own (0 = no): the "
              "paper's 10 games beside the several-hundred-pair run")
        .FlagHidden();
    k.Bool("compare_paper", &SeriesSection::compare_paper, false,
           "put the paper's Tables 2-4 beside ours (automatic in the console report of "
           "principle vs simurosot_default)")
        .Flag("--paper",
              "Print the paper's Tables 2-4 beside ours (automatic for "
              "principle vs simurosot_default)");
    k.String("fidelity_notes", &SeriesSection::fidelity_notes, "",
             "with compare_paper: the notes explaining the figures outside the paper's "
             "range (experiments/paper/fidelity.h), a path relative to the config")
        .Omit([](const SeriesSection& s) { return s.fidelity_notes.empty(); })
        .FlagHidden();
    k.Integer(
         "games", &SeriesSection::games, std::int64_t{0}, 0, 2 * kMaxPairs,
         "play only the first `games` games of the pairs (0 = all 2 * pairs); an odd "
         "count plays the first game of the last pair")
        .Omit([](const SeriesSection& s) { return s.games == 0; })
        .Flag("--games", "Number of games (2N = N side-swapped pairs)")
        .FlagForm("N", [](const std::string& text) {
          // The pairs that hold them, so that `--games 2N --seed S` plays the games of
          // `pitchlab tournament --entrants 'A;B' --pairs N --seed S`.
          const std::optional<std::int64_t> n = ParseInt64(text);
          if (!n || *n < 1 || *n > 2 * kMaxPairs) {
            throw std::invalid_argument(
                fmt::format("must be a whole number of games in [1, {}], got '{}'",
                            2 * kMaxPairs, text));
          }
          return std::vector<FlagAssignment>{{"games", text},
                                             {"/pairs", std::to_string((*n + 1) / 2)}};
        });
    k.String("replay", &SeriesSection::replay, "",
             "also write the first game's replay to this file (changes no game)")
        .JsonAs(nullptr)
        .Flag("--replay", "Write the first game's replay to this file");
    return k;
  }();
  return t;
}

KindOutput SeriesKind::RunSection(const SeriesSection& s, const RunContext& c) const {
  // Read before any game, so a bad notes file fails at once.
  const std::vector<FidelityNote> notes =
      s.fidelity_notes.empty()
          ? std::vector<FidelityNote>{}
          : ReadFidelityNotes(PathInBase(c.base_dir, s.fidelity_notes));
  const std::vector<EntrantPtr> entrants = MakeEntrants({s.home, s.away}, c.base_dir);
  const Schedule schedule(entrants, RoundRobin(2), c.pairs, c.seed,
                          std::make_shared<const MatchConfig>(c.match));
  const std::int64_t games = s.games > 0 ? s.games : schedule.size();
  nlohmann::ordered_json run;
  run["kind"] = "series";
  run["entrants"] = {entrants[0]->spec, entrants[1]->spec};  // without name=
  run["resolved"] = {entrants[0]->def->resolved, entrants[1]->def->resolved};
  run["pairs"] = c.pairs;
  if (s.games > 0) run["games"] = s.games;
  run["seed"] = c.seed;
  run["match"] = MatchConfigJsonObject(c.match);

  EncounterStats all, prefix;
  SeriesGames console;  // the console report's per-game view
  KindOutput out;
  GameRun game_run(run, c.RunnerOptions({"pairs", "games"}));
  game_run.CheckNoGamesBeyond(games);  // before any game
  Progress progress("series", games - std::min(game_run.stored(), games),
                    c.progress && games > 1);
  game_run.ShowProgress(&progress);
  game_run.Play(schedule, 0, games,
                [&](const Job& job, const nlohmann::ordered_json& game) {
                  all.Add(job, game);
                  if (job.pair < s.prefix_pairs) prefix.Add(job, game);
                  console.Add(job, game, StatsOf(job, game));
                  return true;
                });
  progress.Finish();
  out.games_played = game_run.played();
  out.games_resumed = game_run.resumed();
  if (!s.replay.empty() && !console.lines.front().contains("forfeit")) {
    WriteReplay(RecordGame(schedule.At(0), GameHash(console.lines.front())), s.replay,
                WriteTarget::kAlsoDevice);
  }
  const SeriesConsole view{s, c, game_run.replays_selected(), console};
  out.text = SeriesConsoleText(view);
  out.console_json = SeriesConsoleJson(view);

  const nlohmann::ordered_json enc = all.Json(s.home, s.away);
  out.summary["home"] = s.home;
  out.summary["away"] = s.away;
  out.summary["pairs"] = c.pairs;
  out.summary["minutes"] = c.minutes;
  out.summary["all"] = enc;
  out.summary["stats_definitions"] = StatsDefinitionsJson(c.match.stats);
  nlohmann::ordered_json pre;
  if (s.prefix_pairs > 0) {
    pre = prefix.Json(s.home, s.away);
    out.summary["prefix_pairs"] = s.prefix_pairs;
    out.summary["prefix"] = pre;
  }

  std::string& md = out.markdown;
  const std::string home = DisplayName(s.home), away = DisplayName(s.away);
  md += fmt::format(
      "Series: `{}` (home spec) vs `{}`, {} pairs of {:g}-minute games, seed {}.\n\n",
      s.home, s.away, c.pairs, c.minutes, c.seed);
  // The first prefix_pairs pairs are a part of the run only when they are fewer.
  const bool prefix_apart = s.prefix_pairs > 0 && s.prefix_pairs < c.pairs;
  if (s.compare_paper) {
    if (prefix_apart) {
      md += fmt::format("## The paper's size: the first {} pairs ({} games)\n\n{}\n\n",
                        s.prefix_pairs, 2 * s.prefix_pairs, Record(pre));
      md += PaperTableMarkdown(PaperRowsOfEncounter(pre), "home", "default team") + "\n";
    }
    md += fmt::format("## All {} pairs ({} games)\n\n{}\n\n", c.pairs, 2 * c.pairs,
                      Record(enc));
    md += PaperTableMarkdown(PaperRowsOfEncounter(enc), "home", "default team") + "\n";
    md +=
        "The paper's columns are per game over its 10 games (all with its team at home); "
        "ours "
        "are per game over side-swapped pairs, with 95% Student-t intervals over "
        "pairs.\n\n";
    const std::vector<FidelityRow> fidelity =
        FidelityRows(PaperRowsOfEncounter(enc), notes);
    out.summary["fidelity"] = FidelityTableJson(fidelity);
    md += fmt::format("## Fidelity: all {} pairs against the paper's 10 games\n\n",
                      c.pairs);
    md += FidelityTableMarkdown(fidelity) + "\n";
    md +=
        "Inside: our mean lies within the paper's per-game range (its lowest and "
        "highest game, bounds included). Why: the notes of " +
        (s.fidelity_notes.empty() ? std::string("(no notes file)")
                                  : "`" + s.fidelity_notes + "`") +
        " (category: definition, rules, opponent, physics or strategy).\n\n";
  }
  md += StatsDefinitionsMarkdown(c.match.stats) + "\n";
  md += "## Every statistic (all pairs)\n\n" + Record(enc) + "\n\n" +
        StatsTable(enc, home, away);
  if (prefix_apart) {
    md += fmt::format("\n## Every statistic (first {} pairs)\n\n", s.prefix_pairs) +
          StatsTable(pre, home, away);
  } else if (s.prefix_pairs > 0) {
    md += fmt::format(
        "\nThe first {} pairs (prefix_pairs) are all of this run's pairs: "
        "their tables would be the ones above.\n",
        s.prefix_pairs);
  }
  return out;
}

PITCHLAB_REGISTER_KIND(SeriesKind);

}  // namespace
}  // namespace pitchlab
