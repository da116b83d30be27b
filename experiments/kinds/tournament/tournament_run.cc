// kind = "tournament": RunTournament (experiments/tournament/tournament.h) plus the
// crosstable, the ratings plot and summary.md.
#include <fmt/format.h>

#include <cmath>

#include "experiments/plot/interval_chart.h"
#include "experiments/report/markdown.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/tournament/tournament.h"

namespace pitchlab {
namespace {

// The forfeits section of summary.md ("" without forfeits).
std::string ForfeitsMarkdown(const TournamentResult& r) {
  if (r.forfeits.empty()) return "";
  std::string md =
      "\n## Forfeits\n\nA forfeit is a loss for the team that forfeited, whatever the "
      "score; forfeited games keep no replay.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : r.summary["forfeits"]) {
    for (const auto& why : e["reasons"]) {
      rows.push_back({"`" + e["entrant"].get<std::string>() + "`",
                      std::to_string(why["games"].get<std::int64_t>()),
                      why["reason"].get<std::string>(),
                      fmt::format("job {}, tick {}", why["first_job"].get<std::int64_t>(),
                                  why["first_tick"].get<std::int64_t>())});
    }
  }
  return md + MarkdownTable({"entrant", "games", "reason", "first"}, rows);
}

}  // namespace

KindOutput RunTournamentKind(const ExperimentConfig& c, const RunOptions& o) {
  TournamentDef def;
  def.entrants = c.tournament.entrants;
  def.base_dir = c.base_dir;
  def.pairs = c.pairs;
  def.seed = c.seed;
  def.gauntlet = c.tournament.gauntlet;
  def.candidates = c.tournament.candidates;
  def.anchor = c.tournament.anchor;
  def.match = c.match;
  def.threads = o.threads;
  def.out_dir = o.out_dir;
  def.progress = o.progress;
  def.keep_replays = c.keep_replays;
  const TournamentResult r = RunTournament(def);

  KindOutput out;
  out.games_played = r.games_played;
  out.games_resumed = r.games_resumed;
  out.summary = r.summary;
  out.files.emplace_back("crosstable.csv", CrosstableCsv(r));
  out.text = TournamentTable(r);
  if (r.replays_kept > 0) {
    out.text += fmt::format("replays: {} game(s) selected by '{}', in {}/replays/job-<index>.pitchreplay\n",
                            r.replays_kept, c.keep_replays.text(), o.out_dir);
  }

  // Ratings, best first (stable: ties keep the entrants' order).
  std::vector<nlohmann::ordered_json> ratings(r.summary["ratings"].begin(),
                                              r.summary["ratings"].end());
  std::stable_sort(ratings.begin(), ratings.end(), [](const auto& a, const auto& b) {
    return a["elo"].template get<double>() > b["elo"].template get<double>();
  });
  IntervalChart chart;
  chart.title = "Ratings (Elo, 95% interval; anchor = 0)";
  chart.value_label = "Elo relative to " + r.summary["anchor"].get<std::string>();
  chart.reference = 0.0;
  std::vector<std::vector<std::string>> rows;
  int rank = 1;
  auto num = [](const nlohmann::ordered_json& v) {
    return v.is_number() ? v.get<double>() : NAN;
  };
  for (const auto& j : ratings) {
    const std::string label = j.value("name", j["spec"].get<std::string>());
    chart.items.push_back(
        {label, num(j["elo"]),
         j["elo_ci95"][0].is_number() ? num(j["elo_ci95"][0]) : -INFINITY,
         j["elo_ci95"][1].is_number() ? num(j["elo_ci95"][1]) : INFINITY});
    rows.push_back({std::to_string(rank++), "`" + label + "`",
                    WithIntervalOf(j, "elo"), Fixed2(j["points"]),
                    std::to_string(j["games"].get<std::int64_t>())});
  }
  if (!chart.items.empty())
    out.files.emplace_back("ratings.svg", IntervalChartSvg(chart));

  std::string& md = out.markdown;
  md += fmt::format(
      "{} with {} entrants, {} pairs per encounter of {:g}-minute games, seed {}.\n\n",
      c.tournament.gauntlet ? "Gauntlet" : "Round robin", c.tournament.entrants.size(),
      c.pairs, c.minutes, c.seed);
  md += "## Ratings (maximum-likelihood Elo, anchored on `" +
        r.summary["anchor"].get<std::string>() + "` = 0)\n\n";
  md += MarkdownTable({"rank", "entrant", "Elo [95% CI]", "points", "games"}, rows);
  std::string legend;
  for (const auto& j : ratings) {
    if (j.contains("name")) {
      legend += "- `" + j["name"].get<std::string>() + "` = `" + j["spec"].get<std::string>() + "`\n";
    }
  }
  if (!legend.empty()) md += "\nNames:\n\n" + legend;
  if (!ratings.empty() && ratings.front().contains("prior_draws")) {
    const std::string note = fmt::format(
        "Note: a perfect score has no finite maximum-likelihood rating, so these ratings "
        "add {} virtual draw(s) to every encounter (BayesElo's prior, prior_draws in "
        "summary.json); the points and games columns are the real ones.\n",
        Rounded(ratings.front()["prior_draws"].get<double>()));
    md += "\n" + note;
    out.text += note;
  }
  md += "\n![ratings](ratings.svg)\n\n## Encounters (from the first entrant's side)\n\n";
  std::vector<std::vector<std::string>> enc_rows;
  for (const auto& e : r.summary["encounters"]) {
    enc_rows.push_back(
        {"`" + e.value("a_name", e.value("a", std::string())) + "`",
         "`" + e.value("b_name", e.value("b", std::string())) + "`",
         fmt::format("{}-{}-{}", e["wins"].get<std::int64_t>(),
                     e["draws"].get<std::int64_t>(), e["losses"].get<std::int64_t>()),
         WithIntervalOf(e, "score"), WithIntervalOf(e, "elo"),
         WithIntervalOf(e, "goal_diff")});
  }
  md += MarkdownTable({"a", "b", "W-D-L", "score", "Elo", "goal diff / game"}, enc_rows);
  md += "\nCrosstable: crosstable.csv.\n";
  md += ForfeitsMarkdown(r);
  return out;
}

}  // namespace pitchlab
