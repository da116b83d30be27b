// What a tuning run reports (kind "tune"): summary.md's body (the tuned values and what
// changed, the validation tables, the hall of fame) and the console report of
// `pitchlab tune`, from RunTune's result (experiments/tune/tune.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/kinds/kind.h"
#include "experiments/tune/tune.h"

namespace pitchlab {

// What the validation (validation.json, tune_validation.h; null = none was run) says to
// do, as the last lines of the console report and summary.md's conclusion:
//   better     the weighted best - start difference is "improved" (its 95% interval
//              above 0) and the head to head against the defaults is not entirely
//              below 0 Elo: "use: USE_SPEC";
//   worse      the difference's interval is entirely below 0, or the head-to-head Elo
//              interval is: the tuned point is worse, keep the start (START_SPEC);
//   no change  otherwise (the interval holds 0): no improvement found, keep the start;
//   untested   no validation: nothing shows it is better; USE_SPEC to test it.
// The numbers that decide are quoted. Ends with a newline.
struct TuneConclusion {
  std::string verdict;   // "better", "worse", "no improvement", "not validated"
  std::string text;      // the console lines ("conclusion: ...\nuse: ...\n")
  std::string markdown;  // summary.md's paragraph
};
TuneConclusion ConcludeTuning(const nlohmann::ordered_json& validation,
                              const std::string& use_spec, const std::string& start_spec);

KindOutput TuneOutput(const TuneDef& def, const RunContext& run, const TuneResult& r);

}  // namespace pitchlab
