// A tuning run as the tests set it up: the definition and, under their old names, the
// fields of its run context (experiments/run/run_context.h).
#pragma once

#include <string>

#include "experiments/run/run_context.h"
#include "experiments/tune/tune.h"

namespace pitchlab::testing {

struct TestTune : TuneDef {
  std::int64_t pairs_per_candidate = 4;
  std::uint64_t seed = 1;
  MatchConfig match;
  std::string base_dir;
  int threads = 0;
  std::string out_dir;
  bool progress = true;

  RunContext Run() const {
    RunContext r;
    r.pairs = pairs_per_candidate;
    r.seed = seed;
    r.match = match;
    r.minutes = match.half_duration / 30.0;
    r.base_dir = base_dir;
    r.threads = threads;
    r.out_dir = out_dir;
    r.progress = progress;
    return r;
  }
};

// A config's tuning run (kind "tune") with its context.
template <class Config>
TestTune FromConfig(const Config& c) {
  TestTune t;
  static_cast<TuneDef&>(t) = c.template Section<TuneDef>();
  t.pairs_per_candidate = c.pairs;
  t.seed = c.seed;
  t.match = c.match;
  t.base_dir = c.base_dir;
  return t;
}

inline TuneResult RunTune(const TestTune& t) { return pitchlab::RunTune(t, t.Run()); }
inline nlohmann::ordered_json TuneRunJson(const TestTune& t) {
  return pitchlab::TuneRunJson(t, t.Run());
}

}  // namespace pitchlab::testing
