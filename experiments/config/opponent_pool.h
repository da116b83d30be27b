// Opponent pools: weighted strategy specs kept in a file of their own, so that every
// experiment that plays "against the pool" (a sweep's opponents, a tuning's opponents)
// names the same opponents with the same weights. A pool file is TOML:
//
//   title = "strong opponents"      # optional, free text
//   [[opponent]]
//   spec = "principle"              # required: a strategy spec (strategies/core/spec.h)
//   weight = 2.0                    # optional, > 0, default 1
//   [[opponent]]
//   spec = "principle(params=../results/tune_principle/best.toml,name=tuned)"
//
// A weight is the opponent's share of a pooled result (normalised to sum 1 where it is
// used: a sweep's pooled row, a tuning's objective); it never changes which games are
// played. Relative paths inside the specs (params= files, lib= libraries) are read from
// the pool file's own folder, as a config's are read from the config's folder: the specs
// come back rewritten relative to the folder of the file that names the pool, so the
// run records them as that config would have written them.
#pragma once

#include <string>
#include <vector>

namespace pitchlab {

class TomlSection;

// Largest pool file read (bytes) and most opponents in one pool.
inline constexpr std::size_t kMaxPoolFileBytes = 1 << 20;
inline constexpr std::size_t kMaxPoolOpponents = 256;

struct PoolOpponent {
  std::string spec;     // relative to the naming file's folder (see above)
  double weight = 1.0;  // > 0
};

struct OpponentPool {
  std::string path;                     // as named (relative to the naming file's folder)
  std::string title;                    // "" when the file has none
  std::vector<PoolOpponent> opponents;  // in file order, at least one
};

// Reads the pool file `path` named from the folder `base_dir` (absolute, or "" for the
// current directory; base/paths.h PathInBase). Every spec is checked against
// the registry. Throws std::invalid_argument starting "FILE:LINE:COLUMN: " for bad
// TOML, an unknown key, a missing spec, a bad weight, a spec that does not resolve, two
// opponents with the same name, no opponent or more than kMaxPoolOpponents; and
// "pool file 'PATH': ..." when the file cannot be read.
OpponentPool ReadOpponentPool(const std::string& path, const std::string& base_dir);

// The opponents of a config section ([sweep], [tune]): `opponents` with `weights` (one
// per opponent, finite and > 0; 1 each when absent), or `pool` (a pool file read from
// `base_dir`, the config's folder); giving both is an error. Every error starts with the
// key's "FILE:LINE:COLUMN: key '...': ".
struct OpponentList {
  std::vector<std::string> specs;
  std::vector<double> weights;  // one per spec
  std::string pool;             // the pool file as written ("" = listed in the section)
};
OpponentList ReadOpponentList(const TomlSection& s, const std::string& base_dir);

// `weights` divided by their sum (the shares of a pooled result). Throws
// std::invalid_argument for an empty list or a weight that is not finite and > 0.
std::vector<double> NormalisedWeights(const std::vector<double>& weights);

// `spec` with its relative file paths (params=, and every FilePath parameter of the
// strategy, e.g. lib=) read from `from_dir` rewritten to be read from `to_dir`
// (absolute folders, or "" for the current directory), lexically. Nested specs are left
// as they are. Throws std::invalid_argument for a spec that does not parse.
std::string RebaseSpecPaths(const std::string& spec, const std::string& from_dir,
                            const std::string& to_dir);

}  // namespace pitchlab
