// The strategy registry: every strategy registers itself by name in its own .cc file,
//
//   PITCHLAB_REGISTER_STRATEGY(Chaser, "chaser",
//                              "every field robot goes for the ball", ChaserParams());
//
// and is created from a spec string (strategies/core/spec.h) by MakeStrategy. Parameter
// values resolve in three layers: the table's defaults, then a `params=FILE.toml` file
// (strategies/core/params_file.h), then the spec's explicit arguments. Every error is a
// std::invalid_argument (std::runtime_error for an unreadable file) that names the
// spec, the strategy and the parameter and says what is allowed.
//
// Paths in a spec (`params=FILE`, and every parameter declared FilePath, e.g. `lib=`)
// are read relative to the spec's base folder: the folder of the config file that
// names the spec (experiments/config), or the current directory for a spec given on
// the command line or through the Python API (base ""). An absolute path is used as
// it is (PathInBase, base/paths.h: included here, as every user of specs needs it).
// The texts of a definition keep each path as written and never contain the base
// folder, so a run's records do not depend on where it was started; what a file holds
// enters the resolved text instead (a params file's values, a library's hash).
//
// Registration runs during static initialisation, before main; afterwards the registry
// is read-only, so any thread may create strategies.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/paths.h"
#include "strategies/core/params.h"
#include "strategies/core/spec.h"
#include "strategies/core/strategy.h"

namespace pitchlab {

using StrategyFactory = std::function<std::unique_ptr<Strategy>(const ParamValues&)>;
struct StrategyDef;
// Completes a definition once its values are resolved (defaults < file < arguments),
// before its texts are made: may check values against the outside world and set
// parameters derived from it, e.g. `simurosot` puts its library file's content hash
// into `lib_hash`, so that the resolved spec -- and so every run header -- changes when
// the file does. Throws std::invalid_argument (std::runtime_error for an I/O or
// installation problem); the resolver prefixes the spec.
using StrategyDeriver = std::function<void(StrategyDef&)>;
struct StrategyInfo;
// For a strategy whose parameters depend on its spec -- `plugin(lib=...)` and
// `simurosot(lib=...)` take the table the library declares -- makes the StrategyInfo
// that spec is resolved against (the same name; its own table, factory and deriver),
// before any value is read; nullptr keeps the registered one. Throws as a deriver does.
// `base_dir` is the spec's base folder (PathInBase).
using StrategySpecialiser = std::function<std::shared_ptr<const StrategyInfo>(
    const StrategyInfo&, const Spec&, const std::string& base_dir)>;

struct StrategyInfo {
  std::string name;     // an identifier, e.g. "principle"
  std::string summary;  // one line for `pitchlab strategies`
  const ParamTable* params =
      nullptr;                     // the declared parameters (never null once registered)
  StrategyFactory factory;         // receives every parameter, validated
  StrategyDeriver derive;          // optional
  StrategySpecialiser specialise;  // optional
};

// Adds a strategy; the macro below calls it. A bad or duplicate name, a missing table
// or factory is a programming error: std::logic_error (which ends the program when it
// happens during static initialisation, loudly).
bool RegisterStrategy(StrategyInfo info);

// Every registered strategy, sorted by name.
std::vector<const StrategyInfo*> RegisteredStrategies();
// The strategy registered as `name`, or nullptr.
const StrategyInfo* FindStrategy(std::string_view name);

// A strategy definition: a spec resolved once, from which every game builds its teams
// (Make) without parsing anything again. Runs resolve each spec once into a
// StrategyDef and share it between games (StrategyDefPtr); derived definitions
// (a sweep point, a tuning candidate) are made from typed values by WithValues, never
// through spec text.
struct StrategyDef {
  const StrategyInfo* info = nullptr;  // the registered one, or `specialised`
  std::shared_ptr<const StrategyInfo> specialised;  // what a specialiser made (or null)
  ParamValues values;       // every declared parameter, in declaration order
  std::string params_file;  // the params= file the spec named, as written ("" = none)
  // The folder relative paths in the spec are read from: absolute, or "" for the
  // current directory. In no text (canonical, resolved): only resolution uses it.
  std::string base_dir;
  // The parameters set explicitly (spec arguments or WithValues), declaration order.
  std::vector<std::string> explicit_params;
  std::string canonical;  // name, params= file and explicit arguments: Strategy::Name()
  std::string resolved;   // name with EVERY parameter and its value (no params= file):
                          //   self-contained, for manifests; nested specs resolved too

  // A new team with these values, named `canonical` (the factory runs; nothing is
  // parsed); a FilePath parameter reaches the factory as PathInBase(base_dir, value).
  // Throws std::logic_error when the factory returns null.
  std::unique_ptr<Strategy> Make() const;
};
using StrategyDefPtr = std::shared_ptr<const StrategyDef>;

// Parses and validates `spec` (nested strategies included) without creating anything;
// its relative paths are read from `base_dir` (PathInBase; "" = the current
// directory), and so are those of the strategies it nests.
StrategyDef ResolveStrategy(std::string_view spec, const std::string& base_dir = "");
// The same, shared (what runs hold: one definition for all the games of an entrant).
StrategyDefPtr DefineStrategy(std::string_view spec, const std::string& base_dir = "");
// `base` with `values` set (each checked against the table: type and range; nested
// strategies cannot be set this way) and marked explicit, its canonical and resolved
// texts made again. Throws std::invalid_argument naming the strategy and parameter.
StrategyDef WithValues(const StrategyDef& base,
                       const std::vector<std::pair<std::string, ParamValue>>& values);
// Creates the strategy `spec` names: ResolveStrategy(spec).Make(). Throws
// std::invalid_argument for a syntax error, an unknown strategy (listing the registered
// ones, with "did you mean"), an unknown parameter, a wrong type or an out-of-range
// value.
std::unique_ptr<Strategy> MakeStrategy(const std::string& spec);
// ResolveStrategy(spec, base_dir).resolved, e.g.
// "chaser(keeper_line=0.05,...,wall_margin=0.08)".
std::string ResolveSpec(const std::string& spec, const std::string& base_dir = "");

}  // namespace pitchlab

#define PITCHLAB_REGISTRY_CONCAT_INNER(a, b) a##b
#define PITCHLAB_REGISTRY_CONCAT(a, b) PITCHLAB_REGISTRY_CONCAT_INNER(a, b)

// Registers `Class` (a Strategy with a constructor taking `const ParamValues&`) as
// `name` with a one-line `summary` and its ParamTable `table` (an lvalue that outlives
// the program, e.g. a function returning a function-local static).
#define PITCHLAB_REGISTER_STRATEGY(Class, name, summary, table)                   \
  [[maybe_unused]] static const bool PITCHLAB_REGISTRY_CONCAT(                    \
      pitchlab_strategy_registered_, __LINE__) =                                  \
      ::pitchlab::RegisterStrategy(                                               \
          ::pitchlab::StrategyInfo{(name),                                        \
                                   (summary),                                     \
                                   &(table),                                      \
                                   [](const ::pitchlab::ParamValues& values)      \
                                       -> std::unique_ptr<::pitchlab::Strategy> { \
                                     return std::make_unique<Class>(values);      \
                                   },                                             \
                                   {},                                            \
                                   {}})
