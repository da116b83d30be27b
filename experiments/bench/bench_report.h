// What `pitchlab bench` prints (experiments/bench/bench_suite.h): one JSON object, or
// a table of the pairings' seconds per game, floor seconds and their ratio, the
// scaling line, the floor hash and the signature last (`pitchlab bench | tail -1`).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "experiments/bench/bench_suite.h"

namespace pitchlab {

nlohmann::ordered_json BenchJson(const BenchOptions& options, const BenchRun& run);
std::string BenchText(const BenchOptions& options, const BenchRun& run);

// Plays the suite and prints it to `out` (JSON when options.json); returns the exit
// code: 1, with the reason on `err`, when a game played twice gave two hashes.
int RunBench(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pitchlab
