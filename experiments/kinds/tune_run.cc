// kind = "tune": RunTune (experiments/tune/tune.h) into the output folder (it writes
// games.jsonl); its trace, best.toml, validation.json and convergence.svg go out with
// the kind's output, and summary.md is made here.
#include <fmt/format.h>

#include "engine/base/number_format.h"
#include "experiments/report/markdown.h"
#include "experiments/kinds/experiment_runner.h"
#include "strategies/params.h"
#include "strategies/spec.h"

namespace pitchlab {
namespace {

std::string Num(const nlohmann::ordered_json& j) {
  return j.is_number() ? fmt::format("{:.3f}", j.get<double>()) : "n/a";
}

std::string Interval(const nlohmann::ordered_json& ci) {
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
  std::string out = fmt::format("validation on fresh seeds ({} pairs each):\n",
                                v["pairs"].get<int>());
  for (const auto& a : v["against"]) {
    out += fmt::format("  vs {}: best {} {}, start {} {}, difference {} {}{}\n",
                       a["opponent"].get<std::string>(), Num(a["best"]["value"]),
                       Interval(a["best"]["ci95"]), Num(a["start"]["value"]),
                       Interval(a["start"]["ci95"]), Num(a["difference"]["mean"]),
                       Interval(a["difference"]["ci95"]),
                       a["difference"]["improved"].get<bool>() ? " (improved)" : "");
  }
  const auto& h = v["head_to_head"];
  out += fmt::format("  head to head vs {}: score {}, Elo {} {}, SPRT [{}, {}]: {}\n",
                     h["opponent"].get<std::string>(), Num(h["score"]), Num(h["elo"]),
                     Interval(h["elo_ci95"]), Num(h["sprt"]["elo0"]), Num(h["sprt"]["elo1"]),
                     h["sprt"]["status"].get<std::string>());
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
  for (const auto& a : v["against"]) {
    const auto& d = a["difference"];
    rows.push_back({"`" + a["opponent"].get<std::string>() + "`",
                    Rounded(a.value("weight", 1.0), 3),
                    WithInterval(a["best"]["value"], a["best"]["ci95"]),
                    WithInterval(a["start"]["value"], a["start"]["ci95"]),
                    WithInterval(d), d.value("improved", false) ? "yes" : "no"});
  }
  md += MarkdownTable({"opponent", "weight", "best", "start", "difference", "improved"}, rows);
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
                    Rounded(sprt["elo1"].get<double>()), sprt["status"].get<std::string>(),
                    Fixed2(sprt["llr"]))}});
  return md + "\n";
}

// The console report of `pitchlab tune`.
std::string Text(const TuneDef& d, const TuneResult& r) {
  std::string out = fmt::format(
      "tuned {} ({} {} evaluations, {} games{}):\n", d.strategy, d.algorithm, r.evaluations,
      r.summary["games_total"].get<std::int64_t>(),
      r.games_resumed > 0 ? fmt::format(", {} resumed from the stream", r.games_resumed) : "");
  for (const auto& [name, v] : r.best) out += fmt::format("  {} = {}\n", name, FormatDouble(v));
  out += fmt::format("best {}: {} {} (pooled, {} games)\n", d.objective,
                     Num(r.summary["best"]["value"]), Interval(r.summary["best"]["ci95"]),
                     r.best_games);
  if (!r.validation.is_null()) out += ValidationText(r.validation);
  return out;
}

}  // namespace

KindOutput RunTuneKind(const ExperimentConfig& c, const RunOptions& o) {
  TuneDef def = c.tune;
  def.seed = c.seed;
  def.pairs_per_candidate = c.pairs;
  def.match = c.match;
  def.threads = o.threads;
  def.out_dir = o.out_dir;
  def.progress = o.progress;
  const TuneResult r = RunTune(def);

  KindOutput out;
  out.games_played = r.games_played;
  out.games_resumed = r.games_resumed;
  out.summary = r.summary;
  out.files = r.files;
  std::string& md = out.markdown;
  md += fmt::format(
      "Tuning `{}` with {} ({} objective), {} pairs per candidate and opponent, "
      "{:g}-minute games, budget {} games, seed {}.\n\n",
      def.strategy, def.algorithm, def.objective, def.pairs_per_candidate, c.minutes,
      def.budget_games, def.seed);
  md += fmt::format("Best (re-evaluated, {} games): {} = {} [{}, {}]\n\n", r.best_games,
                    def.objective, Fixed2(r.best_value), Fixed2(r.best_lo),
                    Fixed2(r.best_hi));
  md += "Best spec: `" + r.best_spec + "`\n\nStart spec: `" + r.start_spec + "`\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, v] : r.best) rows.push_back({name, Rounded(v)});
  md += MarkdownTable({"parameter", "best"}, rows);
  md += "\nExact values: best.toml.\n";
  md += "\nLoad it as `" + UseSpec(def.strategy, o.out_dir) + "`.\n\n";
  if (!r.validation.is_null()) {
    md += ValidationMarkdown(r.validation);
  }
  md += "![convergence](convergence.svg)\n\nTrace: trace.csv / trace.jsonl.\n";
  out.text = Text(def, r);
  out.text += "use: " + UseSpec(def.strategy, o.out_dir) + "\n";
  return out;
}

}  // namespace pitchlab
