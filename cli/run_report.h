// What `pitchlab run` and the kinds' shortcut commands print after a run: where its
// report is, how many games were played and resumed, the files written.
#pragma once

#include <string>

#include "experiments/kinds/experiment_runner.h"

namespace pitchlab {

// "report: OUT/summary.md  (N games played, M resumed from games.jsonl)\nfiles: ...\n";
// "" for a run that wrote no folder.
std::string RunReportLines(const RunOutcome& r);

}  // namespace pitchlab
