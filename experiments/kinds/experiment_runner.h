// `pitchlab run`: runs one experiment config (experiments/kinds/experiment_config.h)
// and writes its folder:
//   manifest.json  provenance: git state, config hash, resolved config, seeds,
//                  dependency versions, threads, machine, wall time (NOT reproducible)
//   games.jsonl    every game in job order: the data and the checkpoint (resume)
//   games.csv      the same games as a flat table, one row per game (games_csv.h)
//   summary.json   every statistic with its 95% interval (byte-identical on rerun)
//   summary.md     the same as tables
//   points.csv / points.jsonl (sweeps), crosstable.csv (tournaments), the tuning files
//   *.svg          plots, each with a *.png beside it when rsvg-convert is installed
//                  (experiments/report/png_export.h)
// Everything except manifest.json is a pure function of the resolved config: the same
// bytes for any thread count, on a rerun, and after an interrupted run is resumed.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/kinds/experiment_config.h"

namespace pitchlab {

struct RunOptions {
  // The result folder; "" = nothing written (nothing resumed): the run's outputs are only
  // returned (`pitchlab match` without --out). A kind that needs a folder refuses "".
  std::string out_dir;
  std::string replay_dir;  // kept replays; "" = out_dir + "/replays"
  int threads = 0;         // 0 = all cores
  bool progress = true;    // progress on stderr
};

struct RunOutcome {
  std::string out_dir;
  nlohmann::ordered_json summary;       // as summary.json
  std::string markdown;                 // as summary.md
  std::string text;                     // the kind's console report
  nlohmann::ordered_json console_json;  // what its shortcut prints with --json
  std::vector<std::string> files;       // every file written, sorted
  std::int64_t games_played = 0;
  std::int64_t games_resumed = 0;
  double wall_seconds = 0.0;
};

// Runs `config` into options.out_dir (created). Throws std::invalid_argument for a bad
// config or a checkpoint of another run, std::runtime_error for I/O errors. Everything
// that can refuse a run is checked before anything is written: when the config is read
// (a kind's Read and Check, kind_of.h; its Resolved). A run that still ends in an error
// before its first game is recorded leaves nothing it made: no games.jsonl header, no
// empty replays/ or scratch/, no folder it created (a folder that held anything stays).
RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options);

// summary.md's sentence on the match conditions that are not at their defaults
// ("Match conditions other than the defaults (`pitchlab conditions`): `camera.
// position_noise` = 0.002 m (default 0 m)."; with a field preset, field.* keys are
// compared with the preset's values), and "" when every one is (the match length is
// the run's minutes, which the kinds state).
std::string MatchConditionsMarkdown(const MatchConfig& match);

}  // namespace pitchlab
