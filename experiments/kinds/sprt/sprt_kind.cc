// kind = "sprt": a candidate against a baseline on side-swapped pairs until the SPRT
// (experiments/stats/sprt.h) decides, checked after every complete pair, or `pairs`
// pairs were played. The decision depends only on the games before it, so a resumed or
// rerun test stops at the same pair. Its shortcut: `pitchlab test`.
#include <fmt/format.h>

#include "engine/match_config_json.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/kinds/seeds_tables.h"
#include "experiments/report/markdown.h"
#include "experiments/run/game_run.h"
#include "experiments/stats/sprt.h"
#include "experiments/tournament/encounter_tally.h"
#include "experiments/tournament/standings.h"

namespace pitchlab {
namespace {

// A sequential test of a candidate against a baseline on side-swapped pairs, as
// fishtest runs it: pairs are played until the log-likelihood ratio of the pentanomial
// results crosses a bound, or `pairs` pairs were played.
struct SprtSection {
  std::string candidate, baseline;  // strategy specs (required)
  double elo0 = 0.0, elo1 = 20.0;   // logistic Elo under H0 and H1
  double alpha = 0.05, beta = 0.05;
};

nlohmann::ordered_json SprtJson(const SprtSection& s, const stats::SprtResult& r) {
  return {{"elo0", s.elo0},
          {"elo1", s.elo1},
          {"alpha", s.alpha},
          {"beta", s.beta},
          {"llr", r.llr},
          {"lower_bound", r.lower_bound},
          {"upper_bound", r.upper_bound},
          {"result", stats::DecisionName(r.status)}};
}

std::string Markdown(const SprtSection& s, const RunContext& c,
                     const EncounterTally& tally, const stats::SprtResult& r,
                     const nlohmann::ordered_json& summary) {
  std::string md = fmt::format(
      "SPRT of `{}` (candidate) against `{}`: elo0 = {}, elo1 = {}, alpha = {}, beta = "
      "{}, "
      "at most {} pairs of {:g}-minute games, seed {}.\n\n",
      s.candidate, s.baseline, s.elo0, s.elo1, s.alpha, s.beta, c.pairs, c.minutes,
      c.seed);
  md += fmt::format("**{}** after {} pairs: LLR {:.3f} (bounds {:.3f}, {:.3f}).\n\n",
                    r.status == stats::SprtStatus::kContinue
                        ? "undecided (maximum reached)"
                        : std::string("accepted ") + stats::ToString(r.status),
                    tally.pairs().Pairs(), r.llr, r.lower_bound, r.upper_bound);
  const stats::Pentanomial& p = tally.pairs();
  md += MarkdownTable(
      {"W-D-L", "pentanomial [LL, LD+DL, WL+LW+DD, WD+DW, WW]", "score", "Elo"},
      {{fmt::format("{}-{}-{}", tally.games().wins, tally.games().draws,
                    tally.games().losses),
        fmt::format("[{}, {}, {}, {}, {}]", p.counts[0], p.counts[1], p.counts[2],
                    p.counts[3], p.counts[4]),
        WithIntervalOf(summary, "score"), WithIntervalOf(summary, "elo")}});
  return md;
}

std::string Text(const SprtSection& s, const EncounterTally& tally,
                 const stats::SprtResult& r, const nlohmann::ordered_json& summary) {
  const stats::Pentanomial& p = tally.pairs();
  std::string out =
      fmt::format("SPRT elo0={} elo1={} alpha={} beta={}: {} after {} pairs\n", s.elo0,
                  s.elo1, s.alpha, s.beta,
                  r.status == stats::SprtStatus::kContinue
                      ? "undecided (maximum reached)"
                      : std::string("accepted ") + stats::ToString(r.status),
                  p.Pairs());
  out += fmt::format(
      "LLR {:.3f} (bounds {:.3f}, {:.3f}); W-D-L {}-{}-{}; pentanomial [{}, {}, {}, {}, "
      "{}]\n",
      r.llr, r.lower_bound, r.upper_bound, tally.games().wins, tally.games().draws,
      tally.games().losses, p.counts[0], p.counts[1], p.counts[2], p.counts[3],
      p.counts[4]);
  if (summary.contains("elo")) out += "Elo " + WithIntervalOf(summary, "elo") + "\n";
  return out;
}

class SprtKind final : public KindOf<SprtSection> {
 public:
  std::string_view name() const override { return "sprt"; }
  std::string_view summary() const override {
    return "an SPRT of a candidate against a baseline on side-swapped pairs, as fishtest "
           "runs it: pairs until the log-likelihood ratio crosses a bound (or `pairs`)";
  }
  // The header RunSection writes: one encounter of `max_pairs` pairs, ended early when
  // the test decided. The header holds the two teams' resolved specs only; the lines
  // name them as the run was given them, so their names are the first line's.
  std::optional<StreamSchedule> StreamScheduleOf(
      const nlohmann::ordered_json& run,
      const nlohmann::ordered_json* first_game) const override {
    if (!run.is_object() || run.value("kind", "") != "sprt" || first_game == nullptr)
      return std::nullopt;
    StreamSchedule s = StreamScheduleBase(run, "max_pairs", /*with_entrants=*/false);
    const bool swapped = first_game->at("side") == 1;
    s.entrants = {first_game->at(swapped ? "away" : "home").get<std::string>(),
                  first_game->at(swapped ? "home" : "away").get<std::string>()};
    s.encounters = RoundRobin(2);
    s.may_end_early = true;
    return s;
  }
  nlohmann::ordered_json SeedsHeadline(const nlohmann::ordered_json& s) const override {
    nlohmann::ordered_json h = EncounterHeadline(s);
    if (s.contains("sprt")) h["result"] = s["sprt"].value("result", std::string());
    return h;
  }
  std::string SeedsTable(const std::vector<SeedHeadline>& runs) const override {
    return EncounterSeedsTable(runs);
  }
  const KindShortcut* shortcut() const override {
    static const KindShortcut s = [] {
      KindShortcut k;
      k.command = "test";
      k.description =
          "SPRT of a candidate against a baseline on side-swapped pairs "
          "(fishtest-style); "
          "rerun the same command to resume";
      k.config_name = "test";
      k.pairs = 2000;
      k.pairs_flag = "--max-pairs";
      k.pairs_help = "Stop undecided after this many pairs";
      k.default_out = [](const ExperimentConfig&) { return std::string("results/test"); };
      return k;
    }();
    return &s;
  }

 protected:
  const KeyTable<SprtSection>& keys() const override {
    static const KeyTable<SprtSection> t = [] {
      KeyTable<SprtSection> k;
      k.Spec("candidate", &SprtSection::candidate, "the candidate's strategy spec")
          .FlagRequired();
      k.Spec("baseline", &SprtSection::baseline, "the baseline's strategy spec")
          .FlagRequired();
      k.Number("elo0", &SprtSection::elo0, 0.0, -1000, 1000, "logistic Elo under H0");
      k.Number("elo1", &SprtSection::elo1, 20.0, -1000, 1000, "logistic Elo under H1");
      k.Number("alpha", &SprtSection::alpha, 0.05, 1e-6, 0.5, "false-positive rate");
      k.Number("beta", &SprtSection::beta, 0.05, 1e-6, 0.5, "false-negative rate");
      return k;
    }();
    return t;
  }
  void Check(const TomlSection& s, const SectionReading&, SprtSection& t) const override {
    try {
      stats::ValidateSprtConfig({t.elo0, t.elo1, t.alpha, t.beta});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.At("elo1") + e.what());
    }
  }
  std::vector<std::string> SpecsOf(const SprtSection& s) const override {
    return {s.candidate, s.baseline};
  }
  KindOutput RunSection(const SprtSection& s, const RunContext& c) const override;
};

KindOutput SprtKind::RunSection(const SprtSection& s, const RunContext& c) const {
  const stats::SprtConfig config{s.elo0, s.elo1, s.alpha, s.beta};
  stats::ValidateSprtConfig(config);
  const std::vector<EntrantPtr> entrants =
      MakeEntrants({s.candidate, s.baseline}, c.base_dir);
  const Schedule schedule(entrants, RoundRobin(2), c.pairs, c.seed,
                          std::make_shared<const MatchConfig>(c.match));
  nlohmann::ordered_json run;
  run["kind"] = "sprt";
  run["candidate"] = entrants[0]->def->resolved;
  run["baseline"] = entrants[1]->def->resolved;
  run["elo0"] = s.elo0;
  run["elo1"] = s.elo1;
  run["alpha"] = s.alpha;
  run["beta"] = s.beta;
  run["max_pairs"] = c.pairs;
  run["seed"] = c.seed;
  run["match"] = MatchConfigJsonObject(c.match);

  const stats::Sprt sprt(config);
  EncounterTally tally;
  stats::SprtResult result;
  result.lower_bound = sprt.lower_bound();
  result.upper_bound = sprt.upper_bound();
  auto status = [&] {
    return fmt::format("{} LLR {:.2f} [{:.2f}, {:.2f}]", EncounterStatus(tally),
                       result.llr, result.lower_bound, result.upper_bound);
  };
  const GamesPlayed g = PlaySchedule(
      schedule, run, c.RunnerOptions({"max_pairs"}), c.progress, "sprt",
      [&](const Job& job, const nlohmann::ordered_json& game) {
        tally.Add(job, game);
        if (job.side == 1) result = sprt.Evaluate(tally.pairs());
        return result.status == stats::SprtStatus::kContinue;
      },
      status);

  KindOutput out;
  out.games_played = g.played;
  out.games_resumed = g.resumed;
  out.summary = EncounterJson(s.candidate, s.baseline, tally);
  out.summary["sprt"] = SprtJson(s, result);
  out.markdown = Markdown(s, c, tally, result, out.summary);
  out.text = Text(s, tally, result, out.summary);
  return out;
}

PITCHLAB_REGISTER_KIND(SprtKind);

}  // namespace

}  // namespace pitchlab
