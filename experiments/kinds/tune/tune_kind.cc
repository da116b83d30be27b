// kind = "tune": RunTune (experiments/tune/tune.h) into the output folder (it writes
// games.jsonl); its trace, best.toml, validation.json and convergence.svg go out with
// the kind's output, and summary.md is made by tune_report.h. Its shortcut:
// `pitchlab tune`, whose --tune, --fix, --start, --against and --algorithm-option take
// the compact forms of tune_space.h.
#include <fmt/format.h>

#include <algorithm>

#include "base/number_format.h"
#include "base/suggest.h"
#include "experiments/config/opponent_pool.h"
#include "experiments/kinds/kind_of.h"
#include "experiments/kinds/seeds_tables.h"
#include "experiments/kinds/tune/tune_report.h"
#include "experiments/run/stream/game_stream.h"
#include "experiments/run/stream/stream_replay.h"
#include "experiments/tune/tune_def.h"
#include "experiments/tune/tune_space.h"
#include "optimizer/optimizer.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

// A TOML scalar as spec text (for tune.fixed / tune.start / tune.algorithm_options).
std::string ScalarText(const TomlSection& s, const std::string& key,
                       const toml::node& n) {
  if (const auto* d = n.as_floating_point()) return FormatDouble(d->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* t = n.as_string()) return t->get();
  throw std::invalid_argument(TomlWhere(s.file(), n.source()) + ": key '" + s.Path(key) +
                              "': must be a number, boolean or string, got " +
                              TomlTypeDescription(n));
}

std::vector<std::pair<std::string, std::string>> Assignments(const TomlSection& s,
                                                             const std::string& key) {
  std::vector<std::pair<std::string, std::string>> out;
  const toml::table* t = s.Table(key);
  if (t == nullptr) return out;
  for (const auto& [k, n] : KeysInFileOrder(*t)) {
    out.emplace_back(std::string(k->str()),
                     ScalarText(s, key + "." + std::string(k->str()), *n));
  }
  return out;
}

// tune.params (names, or "all") with tune.bounds narrowing some of them.
void ReadTunedParams(const TomlSection& s, TuneDef& d) {
  const std::vector<std::string> params = s.Strings("params", 1);
  d.tune_all = params.size() == 1 && params[0] == "all";
  if (!d.tune_all) {
    for (const std::string& name : params) d.tune.push_back({name, {}, {}});
  }
  const toml::table* bounds = s.Table("bounds");
  if (bounds == nullptr) return;
  const TomlSection b(s.file(), *bounds, s.Path("bounds"));
  for (const auto& [k, n] : *bounds) {
    const std::string name(k.str());
    const std::vector<double> lohi = b.Doubles(name);
    if (lohi.size() != 2)
      throw std::invalid_argument(b.At(name) + "must be [lo, hi] (two numbers)");
    auto it = std::find_if(d.tune.begin(), d.tune.end(),
                           [&](const TunedParam& p) { return p.name == name; });
    if (it == d.tune.end()) {
      throw std::invalid_argument(
          b.At(name) + "bounds for a parameter not in tune.params (" + JoinNames(params) +
          ")" + SuggestionSuffix(name, params));
    }
    it->lo = lohi[0];
    it->hi = lohi[1];
  }
}

// ---- the compact command-line forms (tune_space.h) as TOML

std::string TomlList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (const std::string& i : items) out += (out.size() > 1 ? ", " : "") + TomlString(i);
  return out + "]";
}

// --tune name[=lo:hi],... or all -> params and bounds.
std::vector<FlagAssignment> TuneForm(const std::string& text) {
  bool all = false;
  const std::vector<TunedParam> list = ParseTuneList(text, &all);
  if (all) return {{"params", TomlList({"all"})}};
  std::vector<std::string> names;
  std::string bounds = "{";
  for (const TunedParam& p : list) {
    names.push_back(p.name);
    if (p.lo) {
      bounds += (bounds.size() > 1 ? ", " : "") + TomlString(p.name) + " = [" +
                FormatDouble(*p.lo) + ", " + FormatDouble(*p.hi) + "]";
    }
  }
  std::vector<FlagAssignment> out = {{"params", TomlList(names)}};
  if (bounds.size() > 1) out.push_back({"bounds", bounds + "}"});
  return out;
}

// --fix / --start name=value,... -> a table of texts.
FlagForm AssignmentsForm(const char* flag, const char* key) {
  return [flag, key](const std::string& text) -> std::vector<FlagAssignment> {
    std::string table = "{";
    for (const auto& [k, v] : ParseAssignments(text, flag)) {
      table += (table.size() > 1 ? ", " : "") + TomlString(k) + " = " + TomlString(v);
    }
    return {{key, table + "}"}};
  };
}

// --algorithm-option key=value (repeatable) -> algorithm_options.key.
std::vector<FlagAssignment> AlgorithmOptionForm(const std::string& text) {
  std::vector<FlagAssignment> out;
  for (const auto& [k, v] : ParseAssignments(text, "--algorithm-option")) {
    out.push_back({"algorithm_options." + k, TomlString(v)});
  }
  return out;
}

// --against spec[:weight];...;@FILE -> opponents and weights; a pool file's opponents
// (read from the current directory, as every spec on the command line is) in place.
std::vector<FlagAssignment> AgainstForm(const std::string& text) {
  std::vector<std::string> specs;
  std::string weights = "[";
  auto add = [&](const std::string& spec, double weight) {
    specs.push_back(spec);
    weights += (weights.size() > 1 ? ", " : "") + FormatDouble(weight);
  };
  for (const TuneOpponent& o : ParseOpponents(text)) {
    if (o.spec.empty() || o.spec[0] != '@') {
      add(o.spec, o.weight);
      continue;
    }
    const std::string path = o.spec.substr(1);
    if (path.empty()) {
      throw std::invalid_argument("--against: '@' names no pool file; expected @FILE");
    }
    OpponentPool pool;
    try {
      pool = ReadOpponentPool(path, "");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--against: " + std::string(e.what()));
    }
    for (const PoolOpponent& p : pool.opponents) add(p.spec, p.weight);
  }
  return {{"opponents", TomlList(specs)}, {"weights", weights + "]"}};
}

const KeyTable<TuneDef>& TuneKeys() {
  static const KeyTable<TuneDef> t = [] {
    KeyTable<TuneDef> k;
    k.String("strategy", &TuneDef::strategy, "principle",
             "the strategy to tune: a registry name, or a spec such as "
             "plugin(lib=team.so) for a library's own parameters");
    k.Custom(
         "params", KeyType::kStringList,
         "the parameters to tune, in order, or [\"all\"] (every tunable one)",
         [](const TomlSection& s, const KeyContext&, TuneDef& d) {
           ReadTunedParams(s, d);
         },
         nullptr)
        .Required()
        .Flag(
            "--tune",
            "Parameters to tune: name[=lo:hi],... (bounds narrow the declared range) or "
            "'all' (every tunable parameter)")
        .FlagRequired()
        .FlagForm("LIST", TuneForm);
    k.Custom("bounds", KeyType::kTable,
             "name = [lo, hi] narrowing a tuned parameter's declared range", nullptr,
             nullptr)
        .ReadBy("params")
        .FlagHidden();
    k.Custom(
         "fixed", KeyType::kTable, "name = value: fixed values (not tuned)",
         [](const TomlSection& s, const KeyContext&, TuneDef& d) {
           d.fixed = Assignments(s, "fixed");
         },
         nullptr)
        .Flag("--fix", "Fixed values: name=value,... (not tuned)")
        .FlagForm("LIST", AssignmentsForm("--fix", "fixed"));
    k.Custom(
         "start", KeyType::kTable,
         "name = value: the start point of tuned parameters (others start at their "
         "defaults)",
         [](const TomlSection& s, const KeyContext&, TuneDef& d) {
           d.start = Assignments(s, "start");
         },
         nullptr)
        .Flag("--start",
              "Start point: name=value,... for tuned parameters (others start at their "
              "defaults)")
        .FlagForm("LIST", AssignmentsForm("--start", "start"));
    k.Custom(
         "opponents", KeyType::kSpecList,
         "the opponents' specs (or a pool file: pool); required unless pool",
         [](const TomlSection& s, const KeyContext& ctx, TuneDef& d) {
           const OpponentList list = ReadOpponentList(s, ctx.base_dir);
           d.opponents.clear();
           for (std::size_t i = 0; i < list.specs.size(); ++i) {
             d.opponents.push_back({list.specs[i], list.weights[i]});
           }
         },
         nullptr)
        .Flag(
            "--against",
            "Opponents: spec[:weight][;spec[:weight]...] (weights default to 1); an item "
            "@FILE adds a pool file's opponents with its weights")
        .FlagRequired()
        .FlagForm("LIST", AgainstForm);
    k.Custom("weights", KeyType::kNumberList,
             "one per opponent, > 0 (1 each when absent): their weights in the objective",
             nullptr, nullptr)
        .ReadBy("opponents")
        .FlagHidden();
    k.Custom("pool", KeyType::kString,
             "an opponent pool file (experiments/config/opponent_pool.h) instead of "
             "opponents, read from the config's folder",
             nullptr, nullptr)
        .ReadBy("opponents");
    k.Choice("objective", &TuneDef::objective, "goal_diff", {"score", "goal_diff", "elo"},
             "what to maximize: score (points per game), goal_diff (mean goal difference "
             "per game) or elo");
    k.Choice("algorithm", &TuneDef::algorithm, "cmaes", OptimizerNames(),
             "the optimizer (optimizer/optimizer.h)");
    k.Custom(
         "algorithm_options", KeyType::kTable,
         "key = value options of the algorithm (e.g. restarts = \"ipop\")",
         [](const TomlSection& s, const KeyContext&, TuneDef& d) {
           d.algorithm_options.clear();
           for (const auto& [key, v] : Assignments(s, "algorithm_options")) {
             d.algorithm_options[key] = v;
           }
         },
         nullptr)
        .Flag("--algorithm-option",
              "Algorithm option key=value (repeatable), e.g. restarts=ipop")
        .FlagForm("KEY=VALUE", AlgorithmOptionForm, /*repeatable=*/true);
    k.Integer("population", &TuneDef::population, 0, 0, 10000,
              "candidates per generation (0 = the algorithm's default)");
    k.Number("step", &TuneDef::step, 0.3, 1e-6, 1.0,
             "the initial step, as a fraction of every range (CMA-ES sigma0)");
    k.Integer("budget_games", &TuneDef::budget_games, std::int64_t{400}, 2, 100'000'000,
              "games the search may play (search and re-evaluation; validation is "
              "extra); at least generations x (S x C + 2 x R): S = the candidates the "
              "algorithm asks at once, C (R) = 2 x pairs (reeval pairs) x opponents, 1 "
              "generation when S >= 2, else 2 (experiments/README.md)")
        .FlagRequired();
    k.Integer("reeval_pairs", &TuneDef::reeval_pairs, std::int64_t{0}, 0, kMaxPairs,
              "pairs per opponent when re-evaluating the incumbent (0 = pairs)");
    k.Bool("racing", &TuneDef::racing, false,
           "race: play a generation's pairs in rounds and stop candidates clearly worse "
           "than the leader");
    k.Integer("race_round_pairs", &TuneDef::race_round_pairs, std::int64_t{2}, 1,
              kMaxPairs, "pairs per racing round");
    k.Number("race_z", &TuneDef::race_z, 1.645, 0.0, 10.0,
             "racing: the one-sided z of 'clearly worse' (1.645 = 5%)");
    k.Integer(
        "validation_pairs", &TuneDef::validation_pairs, std::int64_t{40}, 0, kMaxPairs,
        "pairs per validation encounter on fresh seeds (0 = no validation, else 2 or "
        "more: an interval needs two pairs)");
    k.Number("sprt_elo0", &TuneDef::sprt_elo0, 0.0, -1000, 1000,
             "the validation SPRT of best vs defaults: Elo under H0");
    k.Number("sprt_elo1", &TuneDef::sprt_elo1, 10.0, -1000, 1000,
             "the validation SPRT: Elo under H1");
    k.Number("sprt_alpha", &TuneDef::sprt_alpha, 0.05, 1e-6, 0.5,
             "the validation SPRT: false-positive rate");
    k.Number("sprt_beta", &TuneDef::sprt_beta, 0.05, 1e-6, 0.5,
             "the validation SPRT: false-negative rate");
    k.Integer("hall_of_fame", &TuneDef::hall_of_fame, std::int64_t{0}, 0, kMaxHallOfFame,
              "keep up to N of the run's own champions (its changing recommendation) as "
              "extra opponents; 0 = off");
    k.Positive(
        "hall_of_fame_weight", &TuneDef::hall_of_fame_weight, 1.0, kMaxHallOfFameWeight,
        "the objective weight of each champion, in (0, 1e6], beside the opponents' "
        "weights");
    return k;
  }();
  return t;
}

// A run resized by --pairs (smaller than the file's): its budgets shrink with the
// pairs, unless --set gave them (experiment_config.h).
void ScaleBudgets(const SectionReading& r, TuneDef& d) {
  if (r.pairs_override <= 0 || r.pairs_override >= r.file_pairs) return;
  const auto scaled = [&](std::int64_t v) {
    if (v <= 0) return v;
    return std::max<std::int64_t>(
        1, (v * r.pairs_override + r.file_pairs / 2) / r.file_pairs);
  };
  if (!r.Given("tune.budget_games"))
    d.budget_games = std::max<std::int64_t>(2, scaled(d.budget_games));
  if (!r.Given("tune.reeval_pairs")) d.reeval_pairs = scaled(d.reeval_pairs);
  if (!r.Given("tune.validation_pairs") && d.validation_pairs > 0) {
    d.validation_pairs = std::max<std::int64_t>(2, scaled(d.validation_pairs));  // >= 2
  }
  if (!r.Given("tune.race_round_pairs")) d.race_round_pairs = scaled(d.race_round_pairs);
}

// Whether a tuning stream's header tunes a library's strategy (plugin(lib=...),
// simurosot(lib=...)): its "strategy" is the registry name alone, and the spec the run
// named it by (its explicit arguments name every candidate) is not in the header.
bool TunesALibrary(const nlohmann::ordered_json& run) {
  if (!run.contains("strategy_defaults") || !run["strategy_defaults"].is_string())
    return false;
  try {
    for (const Spec::Arg& a : ParseSpec(run["strategy_defaults"].get<std::string>()).args)
      if (a.key == "lib") return true;
  } catch (const std::invalid_argument&) {
    // Not a spec: TuneRunFromJson says what is wrong with the header.
  }
  return false;
}

class TuneKind final : public KindOf<TuneDef> {
 public:
  std::string_view name() const override { return "tune"; }
  std::string_view summary() const override {
    return "tunes a strategy's declared parameters by playing paired games against "
           "opponents, and validates the result on fresh seeds";
  }
  bool keeps_replays() const override { return false; }
  // The header RunTune writes (TuneRunJson): its loop fed the stream's own games.
  std::optional<StreamReplayReport> ReplayStream(
      const nlohmann::ordered_json& run, const std::string& path,
      const StreamReplayOptions& options) const override {
    if (!run.is_object() || run.value("kind", "") != "tune") return std::nullopt;
    if (TunesALibrary(run)) {
      StreamReplayReport r;
      r.followed = false;
      r.notes.push_back(
          path +
          ":1: the tuned strategy is a library's (its 'run.strategy_defaults' names a "
          "lib=): the header does not hold the spec the run named it by, so the "
          "schedule cannot be followed; only the lines themselves are checked");
      return r;
    }
    const TuneRunDef t = TuneRunFromJson(run, options.specs_dir);
    StreamReplay replay(path, options.finished);
    StreamReplayReport report = ReplayTune(t.def, t.run, &replay);
    // A definition this build reads otherwise (a spec's defaults changed since): its
    // loop may ask for other games than the run's did.
    if (const std::string key = FirstDifference(run, TuneRunJson(t.def, t.run));
        !key.empty()) {
      report.notes.push_back(
          path + ":1: the header's 'run." + key +
          "' is not what this build makes of the run it defines (a spec or a "
          "strategy's defaults changed since the run): the games are checked against "
          "the schedule this build's loop asks for");
    }
    return report;
  }
  nlohmann::ordered_json Resolved(const KindSection& s,
                                  const ExperimentConfig& c) const override {
    // The stream's header: the space with its bounds and start, every opponent resolved.
    return TuneRunJson(Of(s), c.Context("", 0, false));
  }
  nlohmann::ordered_json SeedsJson(const KindSection&,
                                   std::uint64_t seed) const override {
    return {{"run_seed", seed},
            {"game_seeds",
             "per seed set of the tuning run (experiments/tune/tune_objective.h); every "
             "game's seed is in games.jsonl"}};
  }
  nlohmann::ordered_json SeedsHeadline(const nlohmann::ordered_json& s) const override {
    return PickKeys(s.value("best", nlohmann::ordered_json::object()), {"value", "ci95"});
  }
  std::string SeedsTable(const std::vector<SeedHeadline>& runs) const override {
    return ValueSeedsTable(runs, "best value");
  }
  const KindShortcut* shortcut() const override {
    static const KindShortcut s = [] {
      KindShortcut k;
      k.command = "tune";
      k.description =
          "Tune a strategy's parameters by playing paired games against opponents; "
          "validate the result on fresh seeds. Rerun the same command to resume an "
          "interrupted run.";
      k.config_name = "tune";
      k.pairs = 4;
      k.minutes = 5.0;
      k.pairs_flag = "--pairs-per-candidate";
      k.pairs_help = "Side-swapped pairs of games per opponent for each candidate";
      k.default_out = [](const ExperimentConfig& c) {
        return "results/tune/" + ParseSpec(c.Section<TuneDef>().strategy).name;
      };
      return k;
    }();
    return &s;
  }

 protected:
  const KeyTable<TuneDef>& keys() const override { return TuneKeys(); }
  void Check(const TomlSection& s, const SectionReading& r, TuneDef& d) const override {
    if (d.validation_pairs == 1) {
      throw std::invalid_argument(s.At("validation_pairs") +
                                  "must be 0 (no validation) or 2 or more (an interval "
                                  "needs two pairs), got 1");
    }
    try {
      BuildTuneSpace(d, r.config.base_dir);
    } catch (const std::exception& e) {
      throw std::invalid_argument(s.Where("params") + ": [tune]: " + e.what());
    }
    ScaleBudgets(r, d);
  }
  std::vector<std::string> SpecsOf(const TuneDef& d) const override {
    std::vector<std::string> specs;
    for (const TuneOpponent& o : d.opponents) specs.push_back(o.spec);
    specs.push_back(d.strategy);
    return specs;
  }
  KindOutput RunSection(const TuneDef& d, const RunContext& c) const override {
    return TuneOutput(d, c, RunTune(d, c));
  }
};

PITCHLAB_REGISTER_KIND(TuneKind);

}  // namespace
}  // namespace pitchlab
