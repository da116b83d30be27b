#include "experiments/kinds/tune/tune_report.h"

#include <fmt/format.h>

#include "base/interval_text.h"
#include "base/number_format.h"
#include "experiments/kinds/tune/tune_changes.h"
#include "experiments/report/markdown.h"
#include "strategies/core/params.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

std::string Num(const nlohmann::ordered_json& j) {
  return j.is_number() ? fmt::format("{:.3f}", j.get<double>()) : "n/a";
}

// "[lo, hi]"; a zero-width interval (samples all alike) says so instead.
std::string Interval(const nlohmann::ordered_json& ci) {
  if (IsZeroSpread(ci)) return kNoSpreadText;
  return "[" + Num(ci.at(0)) + ", " + Num(ci.at(1)) + "]";
}

// The tuned spec loading the best values: `params=` first, the spec's own arguments
// (a library's lib=) kept: "plugin(params=OUT/best.toml,lib=team.so)".
std::string UseSpec(const std::string& strategy, const std::string& out_dir) {
  Spec spec = ParseSpec(strategy);
  Spec::Arg file;
  file.key = "params";
  file.text = out_dir + "/best.toml";
  spec.args.insert(spec.args.begin(), file);
  return spec.ToString();
}

std::string ValidationText(const nlohmann::ordered_json& v) {
  std::string out =
      fmt::format("validation on fresh seeds ({} pairs each):\n", v["pairs"].get<int>());
  for (const auto& a : v["against"]) {
    const std::string champion =
        a.value("champion", false)
            ? fmt::format(" (champion {})", a["opponent_index"].get<std::int64_t>())
            : "";
    out += fmt::format("  vs {}{}: best {} {}, start {} {}, difference {} {}{}\n",
                       a["opponent"].get<std::string>(), champion,
                       Num(a["best"]["value"]), Interval(a["best"]["ci95"]),
                       Num(a["start"]["value"]), Interval(a["start"]["ci95"]),
                       Num(a["difference"]["mean"]), Interval(a["difference"]["ci95"]),
                       a["difference"]["improved"].get<bool>() ? " (improved)" : "");
  }
  const auto& h = v["head_to_head"];
  out += fmt::format("  head to head vs {}: score {}, Elo {} {}, SPRT [{}, {}]: {}\n",
                     h["opponent"].get<std::string>(), Num(h["score"]), Num(h["elo"]),
                     Interval(h["elo_ci95"]), Num(h["sprt"]["elo0"]),
                     Num(h["sprt"]["elo1"]), h["sprt"]["status"].get<std::string>());
  return out;
}

// The validation in summary.md: a table per part (validation.json holds every number).
std::string ValidationMarkdown(const nlohmann::ordered_json& v) {
  std::string md = fmt::format(
      "## Validation (fresh seeds, {} pairs per encounter)\n\nObjective {} of the best "
      "and of the start point against each opponent, and their difference (paired, 95% "
      "interval); improved = the interval is above 0.\n\n",
      v["pairs"].get<std::int64_t>(), v.value("objective", std::string()));
  std::vector<std::vector<std::string>> rows;
  // A hall of fame's rows say which opponents are champions (with their seed index).
  const bool hall = !v["against"].empty() && v["against"][0].contains("champion");
  for (const auto& a : v["against"]) {
    const auto& d = a["difference"];
    rows.push_back({"`" + a["opponent"].get<std::string>() + "`",
                    Rounded(a.value("weight", 1.0), 3),
                    WithInterval(a["best"]["value"], a["best"]["ci95"]),
                    WithInterval(a["start"]["value"], a["start"]["ci95"]),
                    WithInterval(d), d.value("improved", false) ? "yes" : "no"});
    if (hall) {
      rows.back().insert(
          rows.back().begin() + 2,
          a["champion"].get<bool>() ? "yes (" + a["opponent_index"].dump() + ")" : "no");
    }
  }
  std::vector<std::string> header = {"opponent", "weight",     "best",
                                     "start",    "difference", "improved"};
  if (hall) {
    header.insert(header.begin() + 2, "champion (index)");
    md +=
        "The weighted objective is over the fixed opponents (the champions are "
        "listed apart).\n\n";
  }
  md += MarkdownTable(header, rows);
  const auto& h = v["head_to_head"];
  const auto& sprt = h["sprt"];
  md += "\nHead to head, best against `" + h["opponent"].get<std::string>() + "`:\n\n";
  std::string penta;
  for (const auto& c : h["pentanomial"]) penta += (penta.empty() ? "" : ", ") + c.dump();
  md += MarkdownTable(
      {"pairs", "pentanomial", "score", "Elo", "LOS", "SPRT"},
      {{std::to_string(h["pairs"].get<std::int64_t>()), "[" + penta + "]",
        WithIntervalOf(h, "score"), WithIntervalOf(h, "elo"), Fixed2(h["los"]),
        fmt::format("[{}, {}]: {} (LLR {})", Rounded(sprt["elo0"].get<double>()),
                    Rounded(sprt["elo1"].get<double>()),
                    sprt["status"].get<std::string>(), Fixed2(sprt["llr"]))}});
  return md + "\n";
}

// The hall of fame in summary.md: every champion ever admitted.
std::string HallOfFameMarkdown(const nlohmann::ordered_json& h) {
  std::string md = fmt::format(
      "## Hall of fame ({} kept at most, weight {} each)\n\nThe run's recommendation "
      "joined the opponents whenever it changed and differed from all of them; the "
      "oldest left when the hall was full. Value: its pooled value against the fixed "
      "opponents when admitted. Index: its opponent index in the seed contract.\n\n",
      h["size"].get<std::int64_t>(), Rounded(h["weight"].get<double>(), 3));
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : h["champions"]) {
    rows.push_back(
        {c["opponent_index"].dump(), "`" + c["spec"].get<std::string>() + "`",
         c["admitted_generation"].dump(),
         c["dropped_generation"].is_null() ? "kept" : c["dropped_generation"].dump(),
         WithInterval(c["value"], c["ci95"])});
  }
  if (rows.empty()) return md + "No champion was admitted.\n\n";
  return md +
         MarkdownTable({"index", "champion", "admitted (generation)", "dropped", "value"},
                       rows) +
         "\n";
}

// The console report of `pitchlab tune`.
std::string Text(const TuneDef& d, const TuneResult& r) {
  std::string out = fmt::format(
      "tuned {} ({} {} evaluations, {} games{}):\n", d.strategy, d.algorithm,
      r.evaluations, r.summary["games_total"].get<std::int64_t>(),
      r.games_resumed > 0 ? fmt::format(", {} resumed from the stream", r.games_resumed)
                          : "");
  for (const auto& [name, v] : r.best)
    out += fmt::format("  {} = {}\n", name, FormatDouble(v));
  out += fmt::format("best {}: {} {} (pooled, {} games)\n", d.objective,
                     Num(r.summary["best"]["value"]), Interval(r.summary["best"]["ci95"]),
                     r.best_games);
  if (r.summary.contains("hall_of_fame")) {
    const auto& h = r.summary["hall_of_fame"];
    std::int64_t kept = 0;
    for (const auto& c : h["champions"]) kept += c["kept"].get<bool>() ? 1 : 0;
    out += fmt::format("hall of fame: {} champion(s) admitted, {} kept\n",
                       h["champions"].size(), kept);
    for (const auto& c : h["champions"]) {
      out += fmt::format("  [{}] {} (generation {}{})\n", c["opponent_index"].dump(),
                         c["spec"].get<std::string>(), c["admitted_generation"].dump(),
                         c["kept"].get<bool>()
                             ? ", kept"
                             : ", dropped at " + c["dropped_generation"].dump());
    }
  }
  if (!r.validation.is_null()) out += ValidationText(r.validation);
  return out;
}

bool Below0(const nlohmann::ordered_json& ci) {
  return ci.is_array() && ci.size() == 2 && ci[1].is_number() && ci[1].get<double>() < 0;
}

}  // namespace

TuneConclusion ConcludeTuning(const nlohmann::ordered_json& v,
                              const std::string& use_spec,
                              const std::string& start_spec) {
  TuneConclusion c;
  if (v.is_null()) {
    c.verdict = "not validated";
    const std::string why =
        "no validation was run (validation_pairs = 0), so nothing shows that the tuned "
        "point is better than the start";
    c.text = "conclusion: " + why + "; to test it, validate `" + use_spec + "`\n";
    c.markdown = "**Conclusion:** " + why + "; validate `" + use_spec +
                 "` (e.g. rerun with validation_pairs) before using it.\n\n";
    return c;
  }
  const auto& d = v["weighted"]["difference"];
  const auto& h = v["head_to_head"];
  const std::string diff =
      fmt::format("best - start {} {} {} on fresh seeds", Num(d["mean"]),
                  Interval(d["ci95"]), d.value("metric", std::string("per game")));
  const std::string elo = fmt::format("head-to-head Elo against the defaults `{}` {} {}",
                                      h["opponent"].get<std::string>(), Num(h["elo"]),
                                      Interval(h["elo_ci95"]));
  const bool h2h_worse = Below0(h["elo_ci95"]);
  std::string why, advice;
  if (d.value("improved", false) && !h2h_worse) {
    c.verdict = "better";
    why = "validation shows the tuned point is better than the start (" + diff +
          ", interval above 0; " + elo + ")";
    c.text = "conclusion: " + why + "\nuse: " + use_spec + "\n";
    c.markdown = "**Conclusion:** " + why + ": use `" + use_spec + "`.\n\n";
    return c;
  }
  if (Below0(d["ci95"]) || h2h_worse) {
    c.verdict = "worse";
    why = Below0(d["ci95"])
              ? "the tuned point is worse than the start point (" + diff +
                    ", interval entirely below 0)"
              : "the tuned point loses to the strategy's defaults head to head (" + elo +
                    ", interval entirely below 0)";
  } else {
    c.verdict = "no improvement";
    why = "the tuning found no improvement the validation can confirm (" + diff +
          ", not above 0)";
  }
  c.text = "conclusion: " + why + "\nkeep the start point: " + start_spec +
           " (best.toml is not recommended)\n";
  c.markdown = "**Conclusion:** " + why + ": keep the start point `" + start_spec +
               "`; best.toml is not recommended.\n\n";
  return c;
}

KindOutput TuneOutput(const TuneDef& def, const RunContext& c, const TuneResult& r) {
  KindOutput out;
  out.games_played = r.games_played;
  out.games_resumed = r.games_resumed;
  out.summary = r.summary;
  out.files = r.files;
  std::string& md = out.markdown;
  md += fmt::format(
      "Tuning `{}` with {} ({} objective), {} pairs per candidate and opponent, "
      "{:g}-minute games, budget {} games, seed {}.\n\n",
      def.strategy, def.algorithm, def.objective, c.pairs, c.minutes, def.budget_games,
      c.seed);
  md += fmt::format("Best (re-evaluated, {} games): {} = {} [{}, {}]\n\n", r.best_games,
                    def.objective, Fixed2(r.best_value), Fixed2(r.best_lo),
                    Fixed2(r.best_hi));
  md += "Best spec: `" + r.best_spec + "`\n\nStart spec: `" + r.start_spec + "`\n\n";
  md += TuneChangeMarkdown(r.best, r.summary);
  md += "\nExact values: best.toml.\n";
  md += "\nLoad it as `" + UseSpec(def.strategy, c.out_dir) + "`.\n\n";
  if (r.summary.contains("hall_of_fame"))
    md += HallOfFameMarkdown(r.summary["hall_of_fame"]);
  if (!r.validation.is_null()) {
    md += ValidationMarkdown(r.validation);
  }
  const TuneConclusion verdict =
      ConcludeTuning(r.validation, UseSpec(def.strategy, c.out_dir), r.start_spec);
  md += verdict.markdown;
  md += "![convergence](convergence.svg)\n\nTrace: trace.csv / trace.jsonl.\n";
  out.text = Text(def, r);
  out.text += verdict.text;
  return out;
}

}  // namespace pitchlab
