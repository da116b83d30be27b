// Experiment configs: what `pitchlab run experiments/NAME.toml` runs, fully resolved.
//
// A config is a TOML file with top-level keys shared by every kind and one section per
// kind (experiments/README.md has examples; `pitchlab run --keys` lists every key):
//   kind     = "NAME"   required: a registered kind (kind.h: series, sprt, sweep,
//                       tournament, tune)
//   title    = ""       free text for the summary
//   seed     = 1        run seed in [0, 2^63 - 1] (every game seed derives from it)
//   pairs    = 10       side-swapped pairs of games per encounter / sweep point /
//                       tuning candidate, the most an SPRT plays (the size knob)
//   minutes  = 10.0     match length in minutes, the whole match of two equal halves
//                       (the other size knob; experiments/config/match_section.h)
//   keep_replays = ""   games whose replay is kept in OUT/replays, e.g. "own_goals" or
//                       "first:5" (experiments/run/replays/replay_selection.h); kinds
//                       that keep replays only
//   [match]  every match condition of engine/match_config_fields.h by its dotted key
//   [NAME]   the kind's section: the keys its table declares (kind.h).
// Every key has a default except `kind` and each kind's required keys. Loading
// validates everything (types, ranges, unknown keys with "did you mean", strategy specs
// and sweep parameters against the registry) before any game is played; errors are
// std::invalid_argument of the form "FILE:LINE:COLUMN: key 'sweep.design': must be one
// of grid, lhs, slices; got 'grdi'; did you mean 'grid'?" (a value from the command line
// is named by its flag instead of a position).
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "engine/match_config.h"
#include "experiments/kinds/kind.h"
#include "experiments/run/replays/replay_selection.h"

namespace pitchlab {

inline constexpr std::int64_t kMaxPairs = 10'000'000;

struct ExperimentConfig {
  std::string path;  // the file it was read from ("" when a command made it)
  // The folder every relative input path in the config's specs (params=, lib=) is read
  // from: the absolute folder of `path` ("" when a command made it: the current
  // directory). --set values replace keys of the file, so theirs too. In no record:
  // specs keep their paths as written (base/paths.h).
  std::string base_dir;
  std::string name;  // its stem: the default output folder is results/NAME
  // The command line that ran it, every argument as given and shell-quoted (the
  // manifest's "command"; "" when no command line did: the manifest then names the
  // config file). `result_command` is the same without the flags that change no result
  // (--out, --threads, --quiet, --json, --replay-dir): what summary.md quotes for a run
  // made from flags, so two runs that differ only in those write the same summary.
  std::string command;
  std::string result_command;
  const Kind* kind = nullptr;
  std::string title;
  std::uint64_t seed = 1;
  std::int64_t pairs = 10;
  double minutes = 10.0;  // match.half_duration = minutes * 30 s
  MatchConfig match;      // the [match] conditions (the same for every game, but sweep
                          // points that set match conditions)
  ReplaySelection keep_replays;
  std::shared_ptr<const KindSection> section;  // the kind's section, validated

  // The kind's section as its own type. Throws std::logic_error for another kind's.
  template <class S>
  const S& Section() const {
    const auto* s = dynamic_cast<const SectionOf<S>*>(section.get());
    if (s == nullptr) {
      throw std::logic_error(std::string("experiment config: the section is not a ") +
                             typeid(S).name());
    }
    return s->value;
  }
  std::string kind_name() const;
  // The run context of the config's games (run_context.h) with the given way to run.
  RunContext Context(const std::string& out_dir, int threads, bool progress) const;
};

// Overrides from the command line: sizes (zero = keep the file's value) and match
// conditions as KEY=VALUE (`pitchlab run --match`), applied over the file's [match]
// values and validated the same way.
//
// `set` holds `pitchlab run --set KEY=VALUE` (and --seed N as "seed=N"): any key of the
// file by its dotted path ("seed", "tune.budget_games", "tournament.entrants",
// "match.camera.position_noise"), VALUE a TOML value (`3`, `0.5`, `true`, `["a", "b"]`,
// `"text"`; text that is not a TOML value is taken as a string, so `series.home=chaser`
// works, and a key its table declares as text takes VALUE as text). Each replaces (or
// adds) that key before the config is read, so it is checked as the file's keys are,
// its errors naming "--set KEY", and a path in it is read from the config's folder like
// the file's (so the recorded command means the same run wherever it is started). The
// file is checked without them first.
//
// `flags` are a shortcut command's flags made TOML (cli/kind_commands.cc): like `set`,
// each (dotted key, TOML text, the flag that gave it), its errors naming the flag.
//
// `pairs` is the quick-look knob: besides the config's pairs it scales what a kind
// sizes by pairs (a tuning run's budget_games, reeval_pairs and validation_pairs: by the
// same factor, new pairs / the file's pairs, when smaller), unless --set gives them.
struct ConfigOverrides {
  std::int64_t pairs = 0;
  double minutes = 0.0;
  std::vector<std::string> match;
  std::vector<std::string> set;
  struct Flag {
    std::string key, toml, flag;
  };
  std::vector<Flag> flags;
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
// A config made by a command (no file): `root` holds its keys (kind included), named
// `name`, its relative paths read from the current directory; `what` names it in
// messages where no flag does ("pitchlab tournament").
ExperimentConfig MakeExperimentConfig(toml::table root, const std::string& name,
                                      const std::string& what,
                                      const ConfigOverrides& overrides = {});

// The fully resolved config: the shared keys, the kind's section as its kind resolves
// it, plus each strategy spec it names resolved to every parameter value ("resolved").
// Deterministic: the config hash and the manifest are computed from it.
nlohmann::ordered_json ResolvedConfigJson(const ExperimentConfig& config);

}  // namespace pitchlab
