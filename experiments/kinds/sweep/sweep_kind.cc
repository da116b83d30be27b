// kind = "sweep": every point of a grid or Latin hypercube plays `pairs` side-swapped
// pairs against every opponent (a gauntlet of the point specs against the opponents,
// so each (point, opponent) encounter has its own seeds). Writes points.csv and
// points.jsonl (one row per point and opponent, every statistic with its 95% interval)
// and a plot per headline statistic: curves with interval bands (1-D grid), heatmaps
// (2-D grid) or scatter against each parameter (Latin hypercube).
#include <fmt/format.h>

#include "base/seed_streams.h"
#include "engine/match_config_json.h"
#include "experiments/config/opponent_pool.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/kinds/sweep/sweep_points.h"
#include "experiments/kinds/sweep/sweep_report.h"
#include "experiments/run/game_run.h"
#include "experiments/tournament/encounter_stats.h"
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

// Everything that defines the games: the stream's header.
nlohmann::ordered_json SweepHeader(const SweepSection& w, const RunContext& c,
                                   const StrategyDef& base,
                                   const std::vector<SweepPoint>& points,
                                   const std::vector<EntrantPtr>& entrants) {
  const int n_points = static_cast<int>(points.size());
  const int n_opp = static_cast<int>(w.opponents.size());
  nlohmann::ordered_json run;
  run["kind"] = "sweep";
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const EntrantPtr& e : entrants) names.push_back(e->spec);
  run["entrants"] = names;
  nlohmann::ordered_json resolved = nlohmann::ordered_json::array();
  resolved.push_back(base.resolved);
  for (int q = 0; q < n_opp; ++q)
    resolved.push_back(entrants[n_points + q]->def->resolved);
  run["resolved"] = resolved;  // base and opponents: the points only add the swept values
  run["pairs"] = c.pairs;
  run["seed"] = c.seed;
  run["match"] = MatchConfigJsonObject(c.match);
  // The points' entrants name their strategy values; their match conditions are named
  // here, so a stream of another sweep over match conditions is refused on resume.
  if (!points.empty() && points.front().match != nullptr) {
    nlohmann::ordered_json conditions = nlohmann::ordered_json::array();
    for (const SweepPoint& p : points) {
      nlohmann::ordered_json point = nlohmann::ordered_json::object();
      for (std::size_t k = 0; k < w.params.size(); ++k) {
        if (w.params[k].IsMatchCondition()) point[w.params[k].MatchKey()] = p.values[k];
      }
      conditions.push_back(point);
    }
    run["point_match"] = conditions;
  }

  return run;
}

class SweepKind final : public KindOf<SweepSection> {
 public:
  std::string_view name() const override { return "sweep"; }
  std::string_view summary() const override {
    return "every point of a grid or Latin hypercube over a strategy's parameters and "
           "match conditions against opponents: points.csv, curves and heatmaps";
  }
  // The header SweepHeader writes: the points (each a candidate) then the opponents
  // (whose resolved texts follow the base's), a gauntlet.
  std::optional<StreamSchedule> StreamScheduleOf(
      const nlohmann::ordered_json& run, const nlohmann::ordered_json*) const override {
    if (!run.is_object() || run.value("kind", "") != "sweep") return std::nullopt;
    StreamSchedule s = StreamScheduleBase(run);
    if (!run.contains("resolved") || !run.at("resolved").is_array() ||
        run.at("resolved").size() < 2 ||
        run.at("resolved").size() - 1 >= s.entrants.size()) {
      throw std::runtime_error(
          "'run.resolved' does not hold the base and the opponents of 'run.entrants'");
    }
    const int n = static_cast<int>(s.entrants.size());
    const int opponents = static_cast<int>(run.at("resolved").size()) - 1;
    s.encounters = Gauntlet(n, n - opponents);
    return s;
  }
  nlohmann::ordered_json SeedsJson(const KindSection& s,
                                   std::uint64_t seed) const override {
    nlohmann::ordered_json j = Kind::SeedsJson(s, seed);
    if (Of(s).design == "lhs") {
      j["lhs"] = fmt::format("Latin hypercube drawn from Rng(SeedFor(run_seed, 0x{:X}))",
                             kLhsStream);
    }
    return j;
  }

 protected:
  const KeyTable<SweepSection>& keys() const override {
    static const KeyTable<SweepSection> t = [] {
      KeyTable<SweepSection> k;
      k.Spec("strategy", &SweepSection::strategy, "the swept strategy's spec");
      k.Custom(
           "opponents", KeyType::kSpecList, "the opponents' specs (or a pool file: pool)",
           [](const TomlSection& s, const KeyContext& ctx, SweepSection& w) {
             OpponentList o = ReadOpponentList(s, ctx.base_dir);
             w.opponents = std::move(o.specs);
             w.weights = std::move(o.weights);
             w.pool = std::move(o.pool);
           },
           [](const SweepSection& w) { return nlohmann::ordered_json(w.opponents); })
          .Required();
      k.Custom("weights", KeyType::kNumberList,
               "one per opponent, > 0 (1 each when absent): their shares of the pooled "
               "result",
               nullptr,
               [](const SweepSection& w) { return nlohmann::ordered_json(w.weights); })
          .ReadBy("opponents");
      k.Custom("pool", KeyType::kString,
               "an opponent pool file (experiments/config/opponent_pool.h) instead of "
               "opponents, read from the config's folder",
               nullptr,
               [](const SweepSection& w) { return nlohmann::ordered_json(w.pool); })
          .ReadBy("opponents");
      k.Choice(
          "design", &SweepSection::design, "grid", {"grid", "lhs", "slices"},
          "grid (1 or 2 parameters), lhs (a Latin hypercube of samples points) or "
          "slices (each parameter's grid alone, the others at the strategy's values)");
      k.Custom(
           "samples", KeyType::kInteger, "lhs: the number of points",
           [](const TomlSection& s, const KeyContext&, SweepSection& w) {
             w.samples = static_cast<int>(
                 s.Int("samples", 10, 2, static_cast<std::int64_t>(kMaxSweepPoints)));
             if (w.design != "lhs" && s.Has("samples")) {
               throw std::invalid_argument(
                   s.At("samples") +
                   "only a Latin hypercube (design = \"lhs\") takes samples");
             }
           },
           [](const SweepSection& w) {
             return nlohmann::ordered_json(w.design == "lhs" ? w.samples : 0);
           })
          .DefaultText("10")
          .Range(2, kMaxSweepPoints);
      k.Custom(
           "params", KeyType::kTableList,
           "one [[sweep.params]] table per swept parameter: name (a numeric parameter "
           "or match.KEY), min and max with step or count, or values; mark, mark_label",
           [](const TomlSection& s, const KeyContext& ctx, SweepSection& w) {
             ReadSweepParams(s, ctx.base_dir, w);
           },
           [](const SweepSection& w) { return SweepParamsJson(w.params); })
          .Required();
      return k;
    }();
    return t;
  }
  void Check(const TomlSection& s, const SectionReading& r,
             SweepSection& w) const override {
    CheckSweepMatch(s, w, r.config.match);
  }
  std::vector<std::string> SpecsOf(const SweepSection& w) const override {
    std::vector<std::string> specs = w.opponents;
    specs.insert(specs.begin(), w.strategy);
    return specs;
  }
  KindOutput RunSection(const SweepSection& w, const RunContext& c) const override;
};

KindOutput SweepKind::RunSection(const SweepSection& w, const RunContext& c) const {
  const StrategyDef base = ResolveStrategy(w.strategy, c.base_dir);
  const std::vector<SweepPoint> points = SweepPoints(w, base, c.match, c.seed);
  const int n_points = static_cast<int>(points.size());
  const int n_opp = static_cast<int>(w.opponents.size());
  std::vector<EntrantPtr> entrants;
  for (const SweepPoint& p : points) entrants.push_back(p.entrant);
  for (const EntrantPtr& e : MakeEntrants(w.opponents, c.base_dir)) entrants.push_back(e);
  // A point that sets match conditions plays every encounter under its own config.
  std::vector<EncounterDef> encounters = Gauntlet(n_points + n_opp, n_points);
  for (EncounterDef& e : encounters) e.match = points[e.a].match;
  const Schedule schedule(entrants, std::move(encounters), c.pairs, c.seed,
                          std::make_shared<const MatchConfig>(c.match));

  std::vector<EncounterStats> stats(schedule.encounters().size());
  KindOutput out;
  const GamesPlayed g =
      PlaySchedule(schedule, SweepHeader(w, c, base, points, entrants),
                   c.RunnerOptions({"pairs"}, {"entrants", "resolved"}), c.progress,
                   "sweep", [&](const Job& job, const nlohmann::ordered_json& game) {
                     stats[job.encounter].Add(job, game);
                     return true;
                   });
  out.games_played = g.played;
  out.games_resumed = g.resumed;

  // rows[point][opponent]
  SweepTable table{w, c, points, {}, {}};
  if (w.design == "slices") table.base_values = BaseValues(w.params, base);
  auto& rows = table.rows;
  rows.assign(n_points, std::vector<nlohmann::ordered_json>(n_opp));
  for (std::size_t e = 0; e < schedule.encounters().size(); ++e) {
    const EncounterDef& d = schedule.encounters()[e];
    nlohmann::ordered_json j;
    j["point"] = d.a;
    nlohmann::ordered_json values;
    for (std::size_t k = 0; k < w.params.size(); ++k)
      values[w.params[k].name] = points[d.a].values[k];
    j["values"] = values;
    if (points[d.a].slice >= 0) j["slice"] = w.params[points[d.a].slice].name;
    j["opponent"] = entrants[d.b]->spec;
    j["spec"] = entrants[d.a]->spec;
    const nlohmann::ordered_json enc =
        stats[e].Json(entrants[d.a]->spec, entrants[d.b]->spec);
    for (const auto& [k, v] : enc.items()) {
      if (k != "a" && k != "b") j[k] = v;
    }
    rows[d.a][d.b - n_points] = j;
  }

  out.files.emplace_back("points.jsonl", PointsJsonl(table));
  out.files.emplace_back("points.csv", PointsCsv(table));
  const SweepAnswer answer = AnswerSweep(table);
  std::vector<std::string> plots;
  for (auto& [name, svg] : SweepPlots(table, answer)) {
    plots.push_back(name);
    out.files.emplace_back(name, std::move(svg));
  }

  // Summary.
  out.summary["strategy"] = w.strategy;
  out.summary["design"] = w.design;
  out.summary["params"] = [&] {
    std::vector<std::string> n;
    for (const SweepParam& p : w.params) n.push_back(p.name);
    return n;
  }();
  out.summary["opponents"] = w.opponents;
  out.summary["pairs_per_point"] = c.pairs;
  out.summary["minutes"] = c.minutes;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const auto& per_point : rows) {
    for (const auto& j : per_point) all.push_back(j);
  }
  out.summary["points"] = all;
  const nlohmann::ordered_json answer_json = AnswerJson(table, answer);
  for (const auto& [k, v] : answer_json.items()) out.summary[k] = v;
  if (!w.pool.empty()) out.summary["pool"] = w.pool;

  out.markdown = SweepMarkdown(table, answer, plots);
  return out;
}

PITCHLAB_REGISTER_KIND(SweepKind);

}  // namespace

}  // namespace pitchlab
