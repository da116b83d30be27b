// What every run shares, whatever it runs: the run seed, its size, the match conditions,
// where relative paths are read from, and how it runs (threads, output folder, progress,
// kept replays). Experiment kinds (experiments/kinds/kind.h), tournaments and tuning
// runs take one instead of copies of its fields; only the first block defines games.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/match_config.h"
#include "experiments/run/game_run.h"
#include "experiments/run/replays/replay_selection.h"

namespace pitchlab {

struct RunContext {
  // ---- what defines the games
  std::uint64_t seed = 1;   // the run seed (the seed contract: experiments/run/job.h)
  std::int64_t pairs = 10;  // side-swapped pairs per encounter (a kind's size knob)
  double minutes = 10.0;    // match length (whole match, two halves); match.half_duration
                            // is minutes * 30 s
  MatchConfig match;
  // The folder relative paths in specs are read from (the config's; "" = the current
  // directory: base/paths.h).
  std::string base_dir;

  // ---- how it runs (changes no game)
  int threads = 0;         // 0 = all cores
  std::string out_dir;     // "" = nothing written, nothing resumed
  std::string replay_dir;  // kept replays; "" = out_dir + "/replays"
  bool progress = true;    // a progress line on stderr (quiet when not a terminal)
  ReplaySelection keep_replays;

  // Where the kept replays go.
  std::string ReplayFolder() const {
    return !replay_dir.empty() ? replay_dir : out_dir + "/replays";
  }
  // The runner's options for this run, with the stream header's keys that may grow
  // (growable) or gain entries at their end (appendable) on a rerun (game_run.h).
  GameRunOptions RunnerOptions(std::vector<std::string> growable = {},
                               std::vector<std::string> appendable = {}) const {
    return {out_dir, replay_dir,          keep_replays,
            threads, std::move(growable), std::move(appendable),
            nullptr};
  }
};

}  // namespace pitchlab
