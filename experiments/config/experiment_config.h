// Experiment configs: what `pitchlab run experiments/NAME.toml` runs, fully resolved.
//
// A config is a TOML file with top-level keys shared by every kind and one section per
// kind (see experiments/README.md for examples):
//   kind     = "series" | "tournament" | "sweep" | "tune" | "sprt"   (required)
//   title    = ""       free text for the summary
//   seed     = 1        run seed (every game seed derives from it)
//   pairs    = 10       side-swapped pairs of games per encounter / sweep point /
//                       tuning candidate, the most an SPRT plays (the size knob)
//   minutes  = 10.0     match length in minutes, two equal halves (the other size knob)
//   [match]  every match condition of engine/match_config_fields.h by its dotted key
//            (`pitchlab conditions` lists them): field = "vsss",
//            camera.position_noise = 0.002 (or a [match.camera] table), ...; the
//            preset first, then explicit field.* keys. half_duration may replace
//            `minutes` (giving both is an error).
//   [series] [tournament] [sweep] [tune] [sprt]: see the structs below.
// Every key has a default except `kind` and each kind's teams. Loading validates
// everything (types, ranges, unknown keys with "did you mean", strategy specs and sweep
// parameters against the registry) before any game is played; errors are
// std::invalid_argument of the form "FILE:LINE:COLUMN: key 'sweep.design': must be one
// of grid, lhs; got 'grdi'; did you mean 'grid'?".
#pragma once

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/match_config.h"
#include "experiments/run/replays/replay_selection.h"
#include "experiments/tune/tune.h"

namespace pitchlab {

enum class ExperimentKind { kSeries, kTournament, kSweep, kTune, kSprt };
const char* ExperimentKindName(ExperimentKind kind);

struct SeriesSection {
  std::string home, away;  // strategy specs (required)
  // Also summarize the first `prefix_pairs` pairs on their own (0 = no). The schedule
  // is pair-major, so they are exactly the games of a run with pairs = prefix_pairs:
  // one run gives e.g. the paper's 10 games and the several-hundred-pair version.
  std::int64_t prefix_pairs = 0;
  bool compare_paper = false;  // put the paper's Tables 2-4 beside ours in summary.md
  // With compare_paper: the notes explaining the figures outside the paper's range in
  // the fidelity table (experiments/paper/fidelity.h), a path relative to the config's
  // directory; "" = none (every such row then says "not explained yet").
  std::string fidelity_notes;
};

struct TournamentSection {
  std::vector<std::string> entrants;  // strategy specs (required, at least two)
  bool gauntlet = false;
  int candidates = 1;  // gauntlet: the first `candidates` entrants play the rest
  std::string anchor;  // entrant rated 0 ("" = the last one)
};

// One swept parameter: a numeric parameter of the swept strategy, or, when its name is
// "match.KEY", a numeric match condition (each point then plays under its own match
// config). Grid: the values `min, min + step, ..., <= max` (or `count` evenly spaced
// values from min to max, or an explicit `values` list); Latin hypercube: the range
// [min, max].
struct SweepParam {
  std::string name;
  double min = 0.0, max = 0.0;
  double step = 0.0;           // grid; 0 = use count
  int count = 0;               // grid; 0 = use step
  std::vector<double> values;  // grid; explicit values (then min/max/step unused)
  bool integer = false;        // the parameter is declared as an integer
  // A value to mark on the plots and to test against the best points (e.g. the paper's
  // k1 = 0.75); in a slices design the base strategy's value when not given.
  std::optional<double> mark;
  std::string mark_label;  // the mark's legend text ("" = "name = value")

  bool IsMatchCondition() const { return name.starts_with(kMatchPrefix); }
  // How many grid values it gives, before integer rounding merges some (a double: a
  // tiny step gives more than any integer holds).
  double GridCount() const {
    if (!values.empty()) return static_cast<double>(values.size());
    if (step > 0) return std::floor((max - min) / step + 1e-9) + 1.0;
    return count;
  }
  // The match condition's key ("camera.position_noise" for
  // "match.camera.position_noise").
  std::string MatchKey() const { return name.substr(kMatchPrefix.size()); }
  static constexpr std::string_view kMatchPrefix = "match.";
};

// The most points a sweep may have (grid values multiplied, or Latin hypercube samples).
inline constexpr double kMaxSweepPoints = 10000;

struct SweepSection {
  std::string strategy;  // base spec of the swept strategy (required); may hold args
  // At least one (required): listed in `opponents`, or read from the pool file `pool`
  // (experiments/config/opponent_pool.h; then rebased to the config's folder).
  std::vector<std::string> opponents;
  // One per opponent (> 0; 1 each when not given): their shares of the pooled result
  // (the "vs the pool" row of every point). They change no game.
  std::vector<double> weights;
  std::string pool;  // the pool file as written ("" = opponents listed in the config)
  // "grid" (1-D or 2-D), "lhs", or "slices": each parameter's grid swept alone, the
  // others at the base strategy's values (1-D slices through a point, e.g. a tuned one).
  std::string design = "grid";
  int samples = 10;                    // lhs: number of points
  std::vector<SweepParam> params;      // 1 or 2 for a grid, >= 1 for lhs
};

// A sequential test of a candidate against a baseline on side-swapped pairs, as
// fishtest runs it: pairs are played until the log-likelihood ratio of the pentanomial
// results crosses a bound, or `pairs` pairs were played (experiments/stats/sprt.h).
struct SprtSection {
  std::string candidate, baseline;  // strategy specs (required)
  double elo0 = 0.0, elo1 = 20.0;   // logistic Elo under H0 and H1
  double alpha = 0.05, beta = 0.05;
};

struct ExperimentConfig {
  std::string path;     // the file it was read from ("" when a command made it)
  // The folder every relative input path in the config's specs (params=, lib=) is read
  // from: the absolute folder of `path` ("" when a command made it: the current
  // directory). --set values replace keys of the file, so theirs too. In no record:
  // specs keep their paths as written (strategies/core/registry.h).
  std::string base_dir;
  std::string name;     // its stem: the default output folder is results/NAME
  std::string command;  // the command line that made it, when a command did
  ExperimentKind kind = ExperimentKind::kSeries;
  std::string title;
  std::uint64_t seed = 1;
  std::int64_t pairs = 10;
  double minutes = 10.0;  // match.half_duration = minutes * 30 s
  MatchConfig match;      // the [match] conditions (the same for every game, but sweep
                          // points that set match conditions)
  SeriesSection series;
  TournamentSection tournament;
  SweepSection sweep;
  TuneDef tune;  // kind "tune": every TuneDef field; match, seed, pairs set from above
  SprtSection sprt;
  // Games whose replay is kept in OUT/replays (kinds series, tournament, sweep), e.g.
  // "own_goals" or "first:5" (experiments/run/replays/replay_selection.h); default none.
  ReplaySelection keep_replays;
};

// Overrides from the command line: sizes (negative / zero = keep the file's value) and
// match conditions as KEY=VALUE (`pitchlab run --match`), applied over the file's
// [match] values and validated the same way.
//
// `set` holds `pitchlab run --set KEY=VALUE` (and --seed N as "seed=N"): any key of the
// file by its dotted path ("seed", "tune.budget_games", "tournament.entrants",
// "match.camera.position_noise"), VALUE a TOML value (`3`, `0.5`, `true`, `["a", "b"]`,
// `"text"`; text that is not a TOML value is taken as a string, so `series.home=chaser`
// works). Each replaces (or adds) that key before the config is read, so it is checked
// as the file's keys are, its errors naming "--set KEY", and a path in it is read from
// the config's folder like the file's (so the recorded command means the same run
// wherever it is started). The file is checked without them first.
//
// `pairs` is the quick-look knob: besides the config's pairs it scales a tuning run's
// budget_games, reeval_pairs and validation_pairs by the same factor (new pairs / the
// file's pairs, when smaller; at least one generation and one validation pair), unless
// --set gives them.
struct ConfigOverrides {
  std::int64_t pairs = 0;
  double minutes = 0.0;
  std::vector<std::string> match;
  std::vector<std::string> set;
};

// The largest config file read (a config is a few kB; this stops /dev/zero at once).
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

// Reads and validates `path` (see the top of this file). Throws std::runtime_error when
// the file cannot be read (or is larger than kMaxConfigBytes), std::invalid_argument
// for anything invalid. A key an override replaces is validated all the same.
ExperimentConfig LoadExperimentConfig(const std::string& path,
                                      const ConfigOverrides& overrides = {});
// The same from TOML text (`path` only names it in messages; name = its stem).
ExperimentConfig ParseExperimentConfig(const std::string& text, const std::string& path,
                                       const ConfigOverrides& overrides = {});

// The fully resolved config: every field of the kind, defaults included, plus each
// strategy spec resolved to every parameter value ("resolved"). Deterministic: the
// config hash and the manifest are computed from it.
nlohmann::ordered_json ResolvedConfigJson(const ExperimentConfig& config);

}  // namespace pitchlab
