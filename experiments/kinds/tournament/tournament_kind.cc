// kind = "tournament": RunTournament (experiments/tournament/tournament.h) plus the
// crosstable, the ratings plot and summary.md. Its shortcut: `pitchlab tournament`.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/suggest.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/kinds/seeds_tables.h"
#include "experiments/kinds/tournament/standings_compare.h"
#include "experiments/plot/interval_chart.h"
#include "experiments/report/markdown.h"
#include "experiments/tournament/tournament.h"
#include "strategies/core/display_name.h"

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

class TournamentKind final : public KindOf<TournamentDef> {
 public:
  std::string_view name() const override { return "tournament"; }
  std::string_view summary() const override {
    return "a round robin (or gauntlet) between strategy specs: crosstable, Elo with "
           "intervals, ratings";
  }
  // The header RunTournament writes (experiments/tournament/tournament.cc): a round
  // robin, or a gauntlet of its first "candidates".
  std::optional<StreamSchedule> StreamScheduleOf(
      const nlohmann::ordered_json& run, const nlohmann::ordered_json*) const override {
    const std::string kind = run.is_object() ? run.value("kind", "") : "";
    if (kind != "round_robin" && kind != "gauntlet") return std::nullopt;
    StreamSchedule s = StreamScheduleBase(run);
    const int n = static_cast<int>(s.entrants.size());
    s.encounters =
        kind == "gauntlet" ? Gauntlet(n, run.value("candidates", 0)) : RoundRobin(n);
    return s;
  }
  // Every entrant's rating per seed: a row per entrant, a column per seed.
  nlohmann::ordered_json SeedsHeadline(const nlohmann::ordered_json& s) const override {
    nlohmann::ordered_json h = nlohmann::ordered_json::object();
    for (const auto& r : s.value("ratings", nlohmann::ordered_json::array())) {
      h[r["spec"].get<std::string>()] =
          PickKeys(r, {"elo", "elo_ci95", "points", "games"});
    }
    return h;
  }
  std::string SeedsTable(const std::vector<SeedHeadline>& runs) const override {
    std::vector<std::string> entrants;
    for (const SeedHeadline& r : runs) {
      for (auto it = r.headline.begin(); it != r.headline.end(); ++it) {
        if (std::find(entrants.begin(), entrants.end(), it.key()) == entrants.end()) {
          entrants.push_back(it.key());
        }
      }
    }
    std::vector<std::string> header = {"entrant"};
    for (const SeedHeadline& r : runs)
      header.push_back("Elo, seed " + std::to_string(r.seed));
    std::vector<std::vector<std::string>> rows;
    for (const std::string& e : entrants) {
      std::vector<std::string> row = {"`" + e + "`"};
      for (const SeedHeadline& r : runs) {
        row.push_back(r.headline.contains(e) ? WithIntervalOf(r.headline[e], "elo")
                                             : "n/a");
      }
      rows.push_back(row);
    }
    return MarkdownTable(header, rows);
  }
  const KindShortcut* shortcut() const override {
    static const KindShortcut s = [] {
      KindShortcut k;
      k.command = "tournament";
      k.description =
          "Round robin (or gauntlet) between strategies: crosstable, Elo with "
          "intervals, ratings. Rerun the same command to resume an interrupted run.";
      k.config_name = "tournament";
      k.default_out = [](const ExperimentConfig&) {
        return std::string("results/tournament");
      };
      return k;
    }();
    return &s;
  }

 protected:
  const KeyTable<TournamentDef>& keys() const override {
    static const KeyTable<TournamentDef> t = [] {
      KeyTable<TournamentDef> k;
      k.SpecList("entrants", &TournamentDef::entrants, 2, "the entrants' strategy specs")
          .FlagRequired()
          .Flag("--entrants", "Strategy specs separated by ';'");
      k.Bool("gauntlet", &TournamentDef::gauntlet, false,
             "a gauntlet: the first `candidates` entrants play every other entrant")
          .Flag("--gauntlet",
                "Gauntlet: the first --candidates entrants play every other entrant");
      k.Integer(
          "candidates", &TournamentDef::candidates, 1, 1, kMaxScheduleEntrants - 1,
          "gauntlet: how many of the first entrants are candidates (at most all but "
          "one)");
      k.String("anchor", &TournamentDef::anchor, "",
               "the entrant rated 0 (\"\" = the last one)")
          .JsonAs([](const TournamentDef& t) {
            // (entrants are at least two once read; never back() of none)
            return nlohmann::ordered_json(
                t.anchor.empty() && !t.entrants.empty() ? t.entrants.back() : t.anchor);
          });
      k.String("compare_with", &TournamentDef::compare_with, "",
               "a tournament run's folder (relative to this file's) with the same "
               "entrants and anchor, played under other conditions: the report sets "
               "its standings beside these (\"\" = none)")
          .Omit([](const TournamentDef& t) { return t.compare_with.empty(); });
      return k;
    }();
    return t;
  }
  void Check(const TomlSection& s, const SectionReading& r,
             TournamentDef& t) const override {
    if (const std::string e =
            DuplicateEntrantError(MakeEntrants(t.entrants, r.config.base_dir));
        !e.empty()) {
      throw std::invalid_argument(s.At("entrants") + e);
    }
    for (std::size_t i = 0; i < t.entrants.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (DisplayName(t.entrants[i]) == DisplayName(t.entrants[j])) {
          throw std::invalid_argument(
              s.At("entrants") + "entrants " + std::to_string(j + 1) + " and " +
              std::to_string(i + 1) + " have the same name '" +
              DisplayName(t.entrants[i]) + "'; every entrant's name= must differ");
        }
      }
    }
    const std::int64_t most = static_cast<std::int64_t>(t.entrants.size()) - 1;
    if (t.candidates > most) {
      throw std::invalid_argument(
          s.At("candidates") +
          fmt::format("must be an integer in [1, {}], got {}", most, t.candidates));
    }
    if (!t.anchor.empty() &&
        std::find(t.entrants.begin(), t.entrants.end(), t.anchor) == t.entrants.end()) {
      throw std::invalid_argument(s.At("anchor") + "must be one of the entrants (" +
                                  JoinNames(t.entrants) + "); got '" + t.anchor + "'" +
                                  SuggestionSuffix(t.anchor, t.entrants));
    }
    if (!t.compare_with.empty()) {  // refused before anything is written
      try {
        CheckComparable(
            ReadOtherStandings(OtherDir(t, r.config.base_dir), t.compare_with),
            t.entrants, t.anchor.empty() ? t.entrants.back() : t.anchor);
      } catch (const std::exception& e) {
        throw std::invalid_argument(s.At("compare_with") + e.what());
      }
    }
  }
  static std::string OtherDir(const TournamentDef& t, const std::string& base_dir) {
    return (std::filesystem::path(base_dir) / t.compare_with).lexically_normal().string();
  }
  std::vector<std::string> SpecsOf(const TournamentDef& t) const override {
    return t.entrants;
  }
  KindOutput RunSection(const TournamentDef& t, const RunContext& c) const override;
};

KindOutput TournamentKind::RunSection(const TournamentDef& def,
                                      const RunContext& c) const {
  const TournamentResult r = RunTournament(def, c);

  KindOutput out;
  out.games_played = r.games_played;
  out.games_resumed = r.games_resumed;
  out.summary = r.summary;
  out.files.emplace_back("crosstable.csv", CrosstableCsv(r));
  out.text = TournamentTable(r);
  if (r.replays_kept > 0) {
    out.text += fmt::format(
        "replays: {} game(s) selected by '{}', in {}/job-<index>.pitchreplay\n",
        r.replays_kept, c.keep_replays.text(), c.ReplayFolder());
  }

  // Ratings, best first (stable: ties keep the entrants' order).
  std::vector<nlohmann::ordered_json> ratings(r.summary["ratings"].begin(),
                                              r.summary["ratings"].end());
  std::stable_sort(ratings.begin(), ratings.end(), [](const auto& a, const auto& b) {
    return a["elo"].template get<double>() > b["elo"].template get<double>();
  });
  IntervalChart chart;
  chart.title = "Ratings (Elo, 95% interval; anchor = 0)";
  chart.value_label = "Elo relative to " + AnchorName(r.summary);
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
    // The anchor's rating is 0 by definition, not a sample without spread.
    const std::string elo = IsZeroSpread(j["elo_ci95"]) ? Fixed2(j["elo"]) + " (anchor)"
                                                        : WithIntervalOf(j, "elo");
    rows.push_back({std::to_string(rank++), "`" + label + "`", elo, Fixed2(j["points"]),
                    std::to_string(j["games"].get<std::int64_t>())});
  }
  if (!chart.items.empty())
    out.files.emplace_back("ratings.svg", IntervalChartSvg(chart));

  std::string& md = out.markdown;
  md += fmt::format(
      "{} with {} entrants, {} pairs per encounter of {:g}-minute games, seed {}.\n\n",
      def.gauntlet ? "Gauntlet" : "Round robin", def.entrants.size(), c.pairs, c.minutes,
      c.seed);
  md += "## Ratings (maximum-likelihood Elo, anchored on `" + AnchorName(r.summary) +
        "` = 0)\n\n";
  md += MarkdownTable({"rank", "entrant", "Elo [95% CI]", "points", "games"}, rows);
  std::string legend;
  for (const auto& j : ratings) {
    if (j.contains("name")) {
      legend += "- `" + j["name"].get<std::string>() + "` = `" +
                j["spec"].get<std::string>() + "`\n";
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
  if (!def.compare_with.empty()) {
    const StandingsComparison cmp =
        CompareStandings(r.summary, c.match,
                         ReadOtherStandings(OtherDir(def, c.base_dir), def.compare_with));
    out.files.emplace_back("comparison.json", cmp.json.dump(2) + "\n");
    md += "\n" + cmp.markdown;
  }
  return out;
}

PITCHLAB_REGISTER_KIND(TournamentKind);

}  // namespace

}  // namespace pitchlab
