// Experiment kinds: what `pitchlab run CONFIG` runs. Each kind lives in its own folder
// (experiments/kinds/<kind>/) and registers itself by name, as strategies do, with the
// table of its section's keys (experiments/config/key_table.h); nothing else in
// pitchlab names a kind. A config file says `kind = "NAME"` and holds the section
// [NAME]; the loader (experiment_config.h) reads the keys every kind shares and hands
// the section to its kind. A kind may also declare a shortcut command that runs it from
// flags instead of a file (`pitchlab tournament --entrants ...`): its flags are its
// keys' (cli/kind_commands.cc).
//
// Adding a kind = one folder with a .cc that defines a KindOf<Section> (kind_of.h) and
// registers it (PITCHLAB_REGISTER_KIND), and a CMakeLists.txt declaring its layer.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/toml_section.h"
#include "experiments/config/key_table.h"
#include "experiments/run/run_context.h"
#include "experiments/run/stream/stream_replay.h"
#include "experiments/run/stream/stream_schedule.h"

namespace pitchlab {

struct ExperimentConfig;  // experiment_config.h

// What a kind's run produced, before the experiment runner writes the folder's common
// files (experiment_runner.h).
struct KindOutput {
  nlohmann::ordered_json summary;  // the kind's part of summary.json
  std::string markdown;            // the body of summary.md
  std::string text;                // the console report (what its shortcut prints)
  // What its shortcut prints with --json (null: the summary).
  nlohmann::ordered_json console_json;
  // Further files to write: name in the output folder -> text (plots, CSV).
  std::vector<std::pair<std::string, std::string>> files;
  std::int64_t games_played = 0;
  std::int64_t games_resumed = 0;
};

// A kind's section, read and validated: each kind's own struct (SectionOf<S>).
struct KindSection {
  virtual ~KindSection() = default;
};
template <class S>
struct SectionOf final : KindSection {
  S value;
};

// What reading a section may need besides the section: the config with its shared keys
// read, and how the command line resized it.
struct SectionReading {
  const ExperimentConfig& config;
  std::int64_t file_pairs = 0;        // the file's pairs (before --pairs)
  std::int64_t pairs_override = 0;    // --pairs (0 = none)
  std::vector<std::string> set_keys;  // the keys --set gave
  bool Given(const std::string& key) const {
    for (const std::string& k : set_keys) {
      if (k == key) return true;
    }
    return false;
  }
};

// One run of `pitchlab run --seeds`: its seed, its folder (relative to the combined one)
// and the numbers of its summary compared across seeds (Kind::SeedsHeadline).
struct SeedHeadline {
  std::uint64_t seed = 0;
  std::string folder;
  nlohmann::ordered_json headline;
};

// The command that runs a kind from flags (`pitchlab NAME --KEY VALUE ...`).
struct KindShortcut {
  std::string command;      // the subcommand
  std::string description;  // its --help line
  std::string config_name;  // the run's name in summaries and manifests
  // The shared keys' defaults for this command.
  std::int64_t pairs = 10;
  double minutes = 10.0;
  std::string pairs_flag = "--pairs";
  std::string pairs_help = "Side-swapped pairs of games per encounter";
  // The output folder without --out (null or "" = none: the run writes nothing).
  std::function<std::string(const ExperimentConfig&)> default_out;
  // Flags that have a default of their own in this command: flag -> text.
  std::vector<std::pair<std::string, std::string>> flag_defaults;
};

class Kind {
 public:
  virtual ~Kind() = default;
  virtual std::string_view name() const = 0;
  virtual std::string_view summary() const = 0;  // one line for help and docs
  // The section's keys in table order.
  virtual std::vector<const KeyInfo*> Keys() const = 0;
  // Reads and validates the section `s` (an empty table when the file has none).
  // Throws std::invalid_argument "FILE:LINE:COLUMN: key '...': ...".
  virtual std::shared_ptr<const KindSection> Read(const TomlSection& s,
                                                  const SectionReading& r) const = 0;
  // The section's part of the resolved config (the run's identity); `c` holds the
  // shared keys.
  virtual nlohmann::ordered_json Resolved(const KindSection& s,
                                          const ExperimentConfig& c) const = 0;
  // The strategy specs it names, in order (each resolved in the resolved config).
  virtual std::vector<std::string> Specs(const KindSection& s) const = 0;
  // Runs it. Every check that can refuse the run belongs in Read (KindOf::Check), which
  // comes before anything is written; should Run still throw before its first game is
  // recorded, the runner removes what the run made (experiment_runner.h).
  virtual KindOutput Run(const KindSection& s, const RunContext& ctx) const = 0;

  // Whether `keep_replays` applies to its runs.
  virtual bool keeps_replays() const { return true; }
  // The manifest's words on how its games' seeds derive from the run seed.
  virtual nlohmann::ordered_json SeedsJson(const KindSection& s,
                                           std::uint64_t seed) const;
  // Its shortcut command, if it has one.
  virtual const KindShortcut* shortcut() const { return nullptr; }
  // The schedule a game stream's header "run" defines, when it is a header this kind
  // writes (`pitchlab verify` checks every line against it: stream_schedule.h);
  // nullopt for another kind's, and for a kind whose games depend on their results.
  virtual std::optional<StreamSchedule> StreamScheduleOf(
      const nlohmann::ordered_json& run, const nlohmann::ordered_json* first_game) const {
    (void)run, (void)first_game;
    return std::nullopt;
  }
  // A kind whose games depend on their results (tune): follows the run its header "run"
  // defines through the stream at `path`, its loop's every game answered by the
  // stream's line instead of played (stream_replay.h), so `pitchlab verify` checks every
  // line against the schedule the run asks for; nullopt for another kind's header.
  virtual std::optional<StreamReplayReport> ReplayStream(
      const nlohmann::ordered_json& run, const std::string& path,
      const StreamReplayOptions& options) const {
    (void)run, (void)path, (void)options;
    return std::nullopt;
  }
  // `pitchlab run --seeds`: the numbers of a run's summary (its part of summary.json) a
  // reader compares across seeds, and their table in seeds.md (by default a row per seed
  // linking its folder: seeds_tables.h has the shared forms).
  virtual nlohmann::ordered_json SeedsHeadline(
      const nlohmann::ordered_json& summary) const;
  virtual std::string SeedsTable(const std::vector<SeedHeadline>& runs) const;
};

// Registers `kind` (at static initialization: PITCHLAB_REGISTER_KIND). Two kinds of one
// name are a programming error (std::logic_error).
bool RegisterKind(std::unique_ptr<Kind> kind);
// The kind `name`, or null.
const Kind* FindKind(std::string_view name);
// The schedule of a game stream's header, from the kind that wrote it (nullopt: none
// says it is its, or the run has no fixed schedule): Kind::StreamScheduleOf of each.
std::optional<StreamSchedule> StreamScheduleOfAnyKind(
    const nlohmann::ordered_json& run, const nlohmann::ordered_json* first_game);
// The stream followed by the kind that wrote its header (nullopt: none says it is its):
// Kind::ReplayStream of each.
std::optional<StreamReplayReport> ReplayStreamOfAnyKind(
    const nlohmann::ordered_json& run, const std::string& path,
    const StreamReplayOptions& options);
// Every kind, by name.
std::vector<const Kind*> Kinds();
std::vector<std::string> KindNames();

#define PITCHLAB_REGISTER_KIND(Type)                     \
  [[maybe_unused]] static const bool kRegistered##Type = \
      ::pitchlab::RegisterKind(std::make_unique<Type>())

}  // namespace pitchlab
