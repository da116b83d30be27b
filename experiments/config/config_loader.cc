// Reading and validating experiment configs (experiment_config.h).
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/number_format.h"
#include "base/text_file.h"
#include "experiments/config/config_sections.h"
#include "experiments/config/experiment_config.h"
#include "experiments/config/opponent_pool.h"
#include "base/toml_section.h"
#include "experiments/run/job.h"
#include "experiments/stats/sprt.h"
#include "experiments/tune/tune_def.h"
#include "experiments/tune/tune_space.h"
#include "optimizer/optimizer.h"
#include "strategies/core/display_name.h"
#include "strategies/core/params.h"
#include "strategies/core/registry.h"
#include "strategies/core/spec.h"
#include "base/suggest.h"

namespace pitchlab {

namespace {

void ParamsFiles(const Spec& spec, std::vector<std::string>* out) {
  for (const Spec::Arg& a : spec.args) {
    if (a.nested) {
      ParamsFiles(*a.nested, out);
    } else if (a.key == kParamsFileKey) {
      out->push_back(a.text);
    }
  }
}

// For a spec whose params= file cannot be read (the message names the path as tried):
// that a relative path is read from the config's folder, and, when the file is found
// from a folder above it or from the current directory (where a path was read from
// before), the path to write instead.
std::string ParamsFileHint(const std::string& base_dir, const std::string& spec) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  try {
    ParamsFiles(ParseSpec(spec), &files);
  } catch (const std::invalid_argument&) {
    return "";
  }
  std::error_code ec;
  for (const std::string& f : files) {
    const fs::path p(f);
    if (p.is_absolute() || base_dir.empty() || fs::exists(PathInBase(base_dir, f), ec)) {
      continue;
    }
    std::string hint = "; a relative path in a config is read from the config's folder '" +
                       base_dir + "'";
    std::vector<fs::path> places;
    for (fs::path dir = fs::path(base_dir).parent_path(); places.size() < 4 && !dir.empty();
         dir = dir.parent_path()) {
      places.push_back(dir);
      if (dir == dir.parent_path()) break;
    }
    places.push_back(fs::current_path(ec));
    for (const fs::path& dir : places) {
      if (!dir.empty() && fs::exists(dir / p, ec)) {
        const fs::path rel = (dir / p).lexically_normal().lexically_relative(base_dir);
        hint += "; the file is '" + (dir / p).lexically_normal().string() + "': write " +
                std::string(kParamsFileKey) + "=" + FormatSpecScalar(rel.string());
        break;
      }
    }
    return hint;
  }
  return "";
}

}  // namespace

std::string CheckedSpec(const TomlSection& s, const std::string& key,
                        const std::string& spec, const std::string& base_dir) {
  try {
    ResolveSpec(spec, base_dir);
  } catch (const std::exception& e) {
    throw std::invalid_argument(s.At(key) + e.what() + ParamsFileHint(base_dir, spec));
  }
  return spec;
}

std::vector<std::string> CheckedSpecs(const TomlSection& s, const std::string& key,
                                      std::size_t min_size, const std::string& base_dir) {
  std::vector<std::string> specs = s.Strings(key, min_size);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    CheckedSpec(s, key, specs[i], base_dir);
  }
  return specs;
}

namespace {

constexpr std::int64_t kMaxPairs = 10'000'000;

void ReadSeries(const TomlSection& s, ExperimentConfig& c) {
  s.CheckNoUnknownKeys({"home", "away", "prefix_pairs", "compare_paper", "fidelity_notes"});
  c.series.home =
      CheckedSpec(s, "home", s.RequiredString("home", "the home team's strategy spec"),
                  c.base_dir);
  c.series.away =
      CheckedSpec(s, "away", s.RequiredString("away", "the away team's strategy spec"),
                  c.base_dir);
  c.series.prefix_pairs = s.Int("prefix_pairs", 0, 0, kMaxPairs);
  c.series.compare_paper = s.Bool("compare_paper", false);
  c.series.fidelity_notes = s.String("fidelity_notes", "");
}

void ReadTournament(const TomlSection& s, ExperimentConfig& c) {
  s.CheckNoUnknownKeys({"entrants", "gauntlet", "candidates", "anchor"});
  TournamentSection& t = c.tournament;
  t.entrants = CheckedSpecs(s, "entrants", 2, c.base_dir);
  if (const std::string e = DuplicateEntrantError(MakeEntrants(t.entrants, c.base_dir));
      !e.empty()) {
    throw std::invalid_argument(s.At("entrants") + e);
  }
  for (std::size_t i = 0; i < t.entrants.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (DisplayName(t.entrants[i]) == DisplayName(t.entrants[j])) {
        throw std::invalid_argument(s.At("entrants") + "entrants " + std::to_string(j + 1) +
                                    " and " + std::to_string(i + 1) + " have the same name '" +
                                    DisplayName(t.entrants[i]) +
                                    "'; every entrant's name= must differ");
      }
    }
  }
  t.gauntlet = s.Bool("gauntlet", false);
  t.candidates = static_cast<int>(
      s.Int("candidates", 1, 1, static_cast<std::int64_t>(t.entrants.size()) - 1));
  t.anchor = s.String("anchor", "");
  if (!t.anchor.empty() &&
      std::find(t.entrants.begin(), t.entrants.end(), t.anchor) == t.entrants.end()) {
    throw std::invalid_argument(s.At("anchor") + "must be one of the entrants (" +
                                JoinNames(t.entrants) + "); got '" + t.anchor + "'" +
                                SuggestionSuffix(t.anchor, t.entrants));
  }
}

// A TOML scalar as spec text (for tune.fixed / tune.start).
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
    if (lohi.size() != 2) throw std::invalid_argument(b.At(name) + "must be [lo, hi] (two numbers)");
    auto it = std::find_if(d.tune.begin(), d.tune.end(),
                           [&](const TunedParam& p) { return p.name == name; });
    if (it == d.tune.end()) {
      throw std::invalid_argument(b.At(name) + "bounds for a parameter not in tune.params (" +
                                  JoinNames(params) + ")" + SuggestionSuffix(name, params));
    }
    it->lo = lohi[0];
    it->hi = lohi[1];
  }
}

// tune.opponents with tune.weights, or tune.pool (ReadOpponentList, opponent_pool.h).
void ReadTuneOpponents(const TomlSection& s, TuneDef& d) {
  const OpponentList list = ReadOpponentList(s, d.base_dir);
  d.opponents.clear();
  for (std::size_t i = 0; i < list.specs.size(); ++i) {
    d.opponents.push_back({list.specs[i], list.weights[i]});
  }
}

// The search and validation settings.
void ReadTuneSettings(const TomlSection& s, TuneDef& d) {
  d.objective = s.Choice("objective", "goal_diff", {"score", "goal_diff", "elo"});
  d.algorithm = s.Choice("algorithm", "cmaes", OptimizerNames());
  if (const toml::table* o = s.Table("algorithm_options")) {
    const TomlSection os(s.file(), *o, s.Path("algorithm_options"));
    for (const auto& [k, n] : *o) {
      d.algorithm_options[std::string(k.str())] = ScalarText(os, std::string(k.str()), n);
    }
  }
  d.population = static_cast<int>(s.Int("population", 0, 0, 10000));
  d.step = s.Double("step", 0.3, 1e-6, 1.0);
  d.budget_games = s.Int("budget_games", 400, 2, 100'000'000);
  d.reeval_pairs = s.Int("reeval_pairs", 0, 0, kMaxPairs);
  d.racing = s.Bool("racing", false);
  d.race_round_pairs = s.Int("race_round_pairs", 2, 1, kMaxPairs);
  d.race_z = s.Double("race_z", 1.645, 0.0, 10.0);
  d.validation_pairs = s.Int("validation_pairs", 40, 0, kMaxPairs);
  d.hall_of_fame = s.Int("hall_of_fame", 0, 0, kMaxHallOfFame);
  d.hall_of_fame_weight = s.Double("hall_of_fame_weight", 1.0, 0.0, kMaxHallOfFameWeight);
  if (!(d.hall_of_fame_weight > 0.0)) {
    throw std::invalid_argument(s.At("hall_of_fame_weight") +
                                "must be in (0, " + FormatDouble(kMaxHallOfFameWeight) +
                                "] (the objective weight of each champion)");
  }
  d.sprt_elo0 = s.Double("sprt_elo0", 0.0, -1000, 1000);
  d.sprt_elo1 = s.Double("sprt_elo1", 10.0, -1000, 1000);
  d.sprt_alpha = s.Double("sprt_alpha", 0.05, 1e-6, 0.5);
  d.sprt_beta = s.Double("sprt_beta", 0.05, 1e-6, 0.5);
}

void ReadTune(const TomlSection& s, ExperimentConfig& c) {
  s.CheckNoUnknownKeys({"strategy", "params", "bounds", "fixed", "start", "opponents",
                        "weights", "pool", "objective", "algorithm", "algorithm_options",
                        "population", "step", "budget_games", "reeval_pairs", "racing",
                        "race_round_pairs", "race_z", "validation_pairs", "sprt_elo0",
                        "sprt_elo1", "sprt_alpha", "sprt_beta", "hall_of_fame",
                        "hall_of_fame_weight"});
  TuneDef& d = c.tune;
  d.base_dir = c.base_dir;
  d.strategy = s.String("strategy", "principle");
  ReadTunedParams(s, d);
  d.fixed = Assignments(s, "fixed");
  d.start = Assignments(s, "start");
  ReadTuneOpponents(s, d);
  ReadTuneSettings(s, d);
  d.seed = c.seed;
  d.pairs_per_candidate = c.pairs;
  d.match = c.match;
  try {
    BuildTuneSpace(d);
  } catch (const std::exception& e) {
    throw std::invalid_argument(s.Where("params") + ": [tune]: " + e.what());
  }
}

void ReadSprt(const TomlSection& s, ExperimentConfig& c) {
  s.CheckNoUnknownKeys({"candidate", "baseline", "elo0", "elo1", "alpha", "beta"});
  SprtSection& t = c.sprt;
  t.candidate = CheckedSpec(s, "candidate",
                            s.RequiredString("candidate", "the candidate's strategy spec"),
                            c.base_dir);
  t.baseline = CheckedSpec(s, "baseline",
                           s.RequiredString("baseline", "the baseline's strategy spec"),
                           c.base_dir);
  t.elo0 = s.Double("elo0", 0.0, -1000, 1000);
  t.elo1 = s.Double("elo1", 20.0, -1000, 1000);
  t.alpha = s.Double("alpha", 0.05, 1e-6, 0.5);
  t.beta = s.Double("beta", 0.05, 1e-6, 0.5);
  try {
    stats::ValidateSprtConfig({t.elo0, t.elo1, t.alpha, t.beta});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.At("elo1") + e.what());
  }
}

}  // namespace

const char* ExperimentKindName(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::kSeries:
      return "series";
    case ExperimentKind::kTournament:
      return "tournament";
    case ExperimentKind::kSweep:
      return "sweep";
    case ExperimentKind::kTune:
      return "tune";
    case ExperimentKind::kSprt:
      return "sprt";
  }
  return "?";
}

namespace {

// The config's kind (its required key 'kind'), set in `c`; no section of another kind
// may be there.
std::string ReadKind(const TomlSection& top, const std::string& path, ExperimentConfig& c) {
  const std::vector<std::string> kinds = {"series", "tournament", "sweep", "tune", "sprt"};
  top.CheckNoUnknownKeys({"kind", "title", "seed", "pairs", "minutes", "keep_replays",
                          "match", "series", "tournament", "sweep", "tune", "sprt"});
  const std::string kind = [&] {
    if (!top.Has("kind")) {
      throw std::invalid_argument(path + ":1:1: missing required key 'kind' (one of " +
                                  JoinNames(kinds) + ")");
    }
    return top.Choice("kind", "", kinds);
  }();
  c.kind = kind == "series"       ? ExperimentKind::kSeries
           : kind == "tournament" ? ExperimentKind::kTournament
           : kind == "sweep"      ? ExperimentKind::kSweep
           : kind == "tune"       ? ExperimentKind::kTune
                                  : ExperimentKind::kSprt;
  for (const std::string& k : kinds) {
    if (k != kind && top.Has(k)) {
      throw std::invalid_argument(top.At(k) + "section [" + k +
                                  "] does not belong to kind '" + kind + "' (use [" +
                                  kind + "])");
    }
  }
  return kind;
}

// Applies one `--set KEY=VALUE` to the parsed file (experiment_config.h); returns KEY.
std::string ApplySet(const std::string& assignment, toml::table& root) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--set " + assignment +
                                ": must be KEY=VALUE (a dotted config key, e.g. "
                                "tune.budget_games=200 or seed=5)");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
    if (parts.back().empty()) {
      throw std::invalid_argument("--set " + assignment + ": empty part in key '" + key + "'");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const std::string source = "--set " + key;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    parsed = toml::parse("v = " + TomlString(value), source);  // plain text: a string
  }
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (n == nullptr) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (!n->is_table()) {
      throw std::invalid_argument(
          "--set " + assignment + ": '" + parts[i] + "' of key '" + key +
          "' is not a table in the config (it holds " + TomlTypeDescription(*n) + ")");
    }
    t = n->as_table();
  }
  // Moved, not copied: a copy would lose the source ("--set KEY") that errors name.
  t->insert_or_assign(parts.back(), std::move(*parsed.get("v")));
  return key;
}

// Quick look (`--pairs` smaller than the file's): a tuning run's budgets shrink with
// the pairs, unless --set gave them (experiment_config.h).
void ScaleTuneBudgets(std::int64_t file_pairs, const ConfigOverrides& o,
                      const std::vector<std::string>& set_keys, TuneDef& d) {
  if (o.pairs <= 0 || o.pairs >= file_pairs) return;
  const auto given = [&](const char* key) {
    return std::find(set_keys.begin(), set_keys.end(), key) != set_keys.end();
  };
  const auto scaled = [&](std::int64_t v) {
    if (v <= 0) return v;
    return std::max<std::int64_t>(1, (v * o.pairs + file_pairs / 2) / file_pairs);
  };
  if (!given("tune.budget_games")) d.budget_games = std::max<std::int64_t>(2, scaled(d.budget_games));
  if (!given("tune.reeval_pairs")) d.reeval_pairs = scaled(d.reeval_pairs);
  if (!given("tune.validation_pairs") && d.validation_pairs > 0) {
    d.validation_pairs = std::max<std::int64_t>(2, scaled(d.validation_pairs));  // >= 2
  }
  if (!given("tune.race_round_pairs")) d.race_round_pairs = scaled(d.race_round_pairs);
}

}  // namespace

ExperimentConfig ParseExperimentConfig(const std::string& text, const std::string& path,
                                       const ConfigOverrides& overrides) {
  if (!overrides.set.empty()) {
    // The file as it is must be valid: a broken config is broken whatever --set says.
    ConfigOverrides without = overrides;
    without.set.clear();
    ParseExperimentConfig(text, path, without);
  }
  if (!(overrides.minutes == 0.0 || (overrides.minutes >= 0.01 && overrides.minutes <= 120.0))) {
    throw std::invalid_argument("--minutes: must be a finite number in [0.01, 120], got " +
                                FormatDouble(overrides.minutes));
  }
  toml::table root = ParseTomlOrThrow(text, path);
  const std::int64_t file_pairs = [&] {
    const toml::node* n = root.get("pairs");
    return n != nullptr && n->is_integer() ? n->as_integer()->get() : std::int64_t{10};
  }();
  std::vector<std::string> set_keys;
  for (const std::string& a : overrides.set) set_keys.push_back(ApplySet(a, root));
  ExperimentConfig c;
  c.path = path;
  c.base_dir = BaseDirOf(path);
  c.name = std::filesystem::path(path).stem().string();
  const TomlSection top(path, root, "");
  const std::string kind = ReadKind(top, path, c);
  c.title = top.String("title", "");
  if (top.Has("keep_replays")) {
    if (c.kind == ExperimentKind::kTune) {
      throw std::invalid_argument(top.At("keep_replays") +
                                  "keep_replays is for kinds series, tournament and sweep");
    }
    const std::string text = top.String("keep_replays", "");
    try {
      c.keep_replays = ReplaySelection::Parse(text);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(top.At("keep_replays") + e.what());
    }
  }
  c.seed = static_cast<std::uint64_t>(top.Int("seed", 1, 0, INT64_MAX));
  // The file's value is checked even when --pairs replaces it: a broken config is
  // broken whatever the command line says.
  c.pairs = top.Int("pairs", 10, 1, kMaxPairs);
  if (overrides.pairs > 0) c.pairs = overrides.pairs;
  ReadMatch(top, overrides, c);  // minutes and [match]
  const toml::table* section = top.Table(kind);
  toml::table empty;
  const TomlSection s(path, section != nullptr ? *section : empty, kind);
  switch (c.kind) {
    case ExperimentKind::kSeries:
      ReadSeries(s, c);
      break;
    case ExperimentKind::kTournament:
      ReadTournament(s, c);
      break;
    case ExperimentKind::kSweep:
      ReadSweep(s, c);
      break;
    case ExperimentKind::kTune:
      ReadTune(s, c);
      ScaleTuneBudgets(file_pairs, overrides, set_keys, c.tune);
      break;
    case ExperimentKind::kSprt:
      ReadSprt(s, c);
      break;
  }
  if (c.kind == ExperimentKind::kSeries && c.series.prefix_pairs > c.pairs) {
    c.series.prefix_pairs = c.pairs;  // a shrunk run (--pairs) keeps a valid prefix
  }
  return c;
}

ExperimentConfig LoadExperimentConfig(const std::string& path,
                                      const ConfigOverrides& overrides) {
  return ParseExperimentConfig(ReadTextFile(path, "experiment config", kMaxConfigBytes), path,
                               overrides);
}

}  // namespace pitchlab
