// kind = "series": one home spec against one away spec, `pairs` side-swapped pairs.
#include <fmt/format.h>

#include "engine/match_config_json.h"
#include "experiments/report/markdown.h"
#include "experiments/paper/fidelity.h"
#include "experiments/paper/paper_tables.h"
#include "experiments/tournament/encounter_stats.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/run/game_run.h"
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

}  // namespace

KindOutput RunSeriesKind(const ExperimentConfig& c, const RunOptions& o) {
  const SeriesSection& s = c.series;
  // Read before any game, so a bad notes file fails at once.
  const std::vector<FidelityNote> notes =
      s.fidelity_notes.empty() ? std::vector<FidelityNote>{}
                               : ReadFidelityNotes(PathInBase(c.base_dir, s.fidelity_notes));
  const std::vector<EntrantPtr> entrants = MakeEntrants({s.home, s.away}, c.base_dir);
  const Schedule schedule(entrants, RoundRobin(2), c.pairs, c.seed,
                          std::make_shared<const MatchConfig>(c.match));
  nlohmann::ordered_json run;
  run["kind"] = "series";
  run["entrants"] = {entrants[0]->spec, entrants[1]->spec};  // without name=
  run["resolved"] = {entrants[0]->def->resolved, entrants[1]->def->resolved};
  run["pairs"] = c.pairs;
  run["seed"] = c.seed;
  run["match"] = MatchConfigJsonObject(c.match);

  EncounterStats all, prefix;
  KindOutput out;
  const GamesPlayed g = PlaySchedule(
      schedule, run, {o.out_dir, "", c.keep_replays, o.threads, {"pairs"}, {}}, o.progress, "series",
      [&](const Job& job, const nlohmann::ordered_json& game) {
        all.Add(job, game);
        if (job.pair < s.prefix_pairs) prefix.Add(job, game);
        return true;
      });
  out.games_played = g.played;
  out.games_resumed = g.resumed;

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
    const std::vector<FidelityRow> fidelity = FidelityRows(PaperRowsOfEncounter(enc), notes);
    out.summary["fidelity"] = FidelityTableJson(fidelity);
    md += fmt::format("## Fidelity: all {} pairs against the paper's 10 games\n\n",
                      c.pairs);
    md += FidelityTableMarkdown(fidelity) + "\n";
    md += "Inside: our mean lies within the paper's per-game range (its lowest and "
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
    md += fmt::format("\nThe first {} pairs (prefix_pairs) are all of this run's pairs: "
                      "their tables would be the ones above.\n",
                      s.prefix_pairs);
  }
  return out;
}

}  // namespace pitchlab
