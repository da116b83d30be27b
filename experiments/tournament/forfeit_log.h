// The forfeits of a run, per entrant (experiments/run/game_outcome.h), for summaries:
// how many games each entrant forfeited and why, the reasons grouped by their text
// (with the first game and tick of each). Fed game by game in job order, so its output
// is the same whatever the thread count and whether games were resumed.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/run/job.h"

namespace pitchlab {

class ForfeitLog {
 public:
  // `entrant` is the index of the game's home (away) entrant in the run's list, as
  // `home_entrant` and `away_entrant`; nothing happens for a game without a forfeit.
  void Add(const Job& job, const nlohmann::ordered_json& game, int home_entrant,
           int away_entrant);
  bool empty() const { return by_entrant_.empty(); }
  std::int64_t total() const;

  // [{"entrant": spec, "forfeits": n, "reasons": [{"reason", "games", "first_job",
  // "first_tick"}]}], entrants in their order; `specs` names them.
  nlohmann::ordered_json Json(const std::vector<std::string>& specs) const;
  // Console lines, "" when there is none:
  //   Forfeits (each a loss for the team that forfeited; no replay is kept)
  //     simurosot(lib=bad.so): 4 of its games
  //       4 x Strategy: killed by signal SIGSEGV (Segmentation fault) (first: job 1, tick
  //       30)
  std::string Text(const std::vector<std::string>& specs) const;

 private:
  struct Reason {
    std::string text;
    std::int64_t games = 0;
    std::int64_t first_job = 0;
    std::int64_t first_tick = 0;
  };
  struct Entrant {
    std::int64_t forfeits = 0;
    std::vector<Reason> reasons;  // in order of first appearance
  };
  std::map<int, Entrant> by_entrant_;
};

}  // namespace pitchlab
