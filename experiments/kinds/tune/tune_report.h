// What a tuning run reports (kind "tune"): summary.md's body (the tuned values and what
// changed, the validation tables, the hall of fame) and the console report of
// `pitchlab tune`, from RunTune's result (experiments/tune/tune.h).
#pragma once

#include "experiments/kinds/kind.h"
#include "experiments/tune/tune.h"

namespace pitchlab {

KindOutput TuneOutput(const TuneDef& def, const RunContext& run, const TuneResult& r);

}  // namespace pitchlab
