// Verifying a run's folder (`pitchlab verify DIR`): its game stream (games.jsonl, or
// games.jsonl.gz when only that is there: stream_gzip.h) as VerifyStream checks it
// (stream_verify.h), its kept replays, and its manifest's game count against the
// stream's (a manifest is written when a run is complete, so the two agree for every
// finished run, and every game of its schedule is in the stream); a folder holding both
// forms must hold the same games in both. The specs' relative paths are read from the
// folder the manifest names ("specs_folder": the config's, relative to the run's).
#pragma once

#include <string>

#include "experiments/run/stream/stream_verify.h"

namespace pitchlab {

struct FolderVerification {
  std::string stream;  // the games.jsonl (or games.jsonl.gz) verified
  VerifyReport report;
};

// `target` is a run's folder or a games.jsonl (.gz). `options`' replay_dir, specs_dir
// and finished are filled in from the folder. Throws std::runtime_error when there is no
// stream to verify.
FolderVerification VerifyRunFolder(const std::string& target, VerifyOptions options);

}  // namespace pitchlab
