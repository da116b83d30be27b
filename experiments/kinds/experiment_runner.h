// `pitchlab run`: runs one experiment config (experiments/config/experiment_config.h)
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

#include "experiments/config/experiment_config.h"

namespace pitchlab {

struct RunOptions {
  std::string out_dir;   // required
  int threads = 0;       // 0 = all cores
  bool progress = true;  // progress on stderr
};

// What one kind's runner produced (before the common files are written).
struct KindOutput {
  nlohmann::ordered_json summary;  // the kind's part of summary.json
  std::string markdown;            // the body of summary.md
  std::string text;                // the console report (what the kind's command prints)
  // Further files to write: name in the output folder -> text (plots, CSV).
  std::vector<std::pair<std::string, std::string>> files;
  std::int64_t games_played = 0;
  std::int64_t games_resumed = 0;
};

struct RunOutcome {
  std::string out_dir;
  nlohmann::ordered_json summary;  // as summary.json
  std::string markdown;            // as summary.md
  std::string text;                // the kind's console report
  std::vector<std::string> files;  // every file written, sorted
  std::int64_t games_played = 0;
  std::int64_t games_resumed = 0;
  double wall_seconds = 0.0;
};

// Runs `config` into options.out_dir (created). Throws std::invalid_argument for a bad
// config or a checkpoint of another run, std::runtime_error for I/O errors.
RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options);

// The kinds (one file each).
KindOutput RunSeriesKind(const ExperimentConfig& config, const RunOptions& options);
KindOutput RunTournamentKind(const ExperimentConfig& config, const RunOptions& options);
KindOutput RunSweepKind(const ExperimentConfig& config, const RunOptions& options);
KindOutput RunTuneKind(const ExperimentConfig& config, const RunOptions& options);
KindOutput RunSprtKind(const ExperimentConfig& config, const RunOptions& options);

}  // namespace pitchlab
