// A tournament's standings beside another run's of the same entrants
// (`[tournament] compare_with = "../results/round_robin"`): the same round robin under
// other conditions (another physics preset, camera noise, a referee profile), and which
// entrants and encounters transfer.
//
//   ratings     each entrant's rank and Elo (95% interval) in both runs, the change, and
//               a verdict: "holds" when the two intervals overlap, else "rises" or
//               "falls" (the anchor, 0 in both, is "(anchor)"); both runs must have the
//               same entrants and the same anchor
//   rank_correlation  Spearman's rho between the two rankings (ties: average ranks)
//   encounters  each encounter's score (95% interval) in both, from the same side, and
//               what became of its decision: a score interval above 0.5 is "a wins",
//               below "b wins", else "open"; "holds", "reversed", "decided -> open" or
//               "open -> decided"
//
// The other run is read from its folder's summary.json (and its match conditions from
// its manifest.json), so the comparison is a pure function of the two runs' results:
// rerunning gives the same bytes while the other folder is unchanged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/match_config.h"

namespace pitchlab {

struct OtherStandings {
  std::string label;                  // as the config gives it (the compare_with path)
  nlohmann::ordered_json tournament;  // its summary.json's "tournament"
  std::string conditions;  // its match conditions off the defaults, or "the defaults"
};

// Reads the folder `dir` (summary.json of a tournament; manifest.json for its
// conditions, when there). Throws std::invalid_argument naming the file and what is
// wrong: missing, not JSON, not a tournament's summary.
OtherStandings ReadOtherStandings(const std::string& dir, const std::string& label);

// Throws std::invalid_argument when the two cannot be compared: other entrants (named)
// or another anchor. `entrants` and `anchor` are this run's.
void CheckComparable(const OtherStandings& other,
                     const std::vector<std::string>& entrants, const std::string& anchor);

// The match conditions off their defaults as "physics = firasim, ..." ("the defaults").
std::string ConditionsText(const MatchConfig& match);

struct StandingsComparison {
  nlohmann::ordered_json json;  // comparison.json
  std::string markdown;         // the summary.md section
};

// `tournament` is this run's summary ("encounters", "ratings", "anchor").
StandingsComparison CompareStandings(const nlohmann::ordered_json& tournament,
                                     const MatchConfig& match,
                                     const OtherStandings& other);

}  // namespace pitchlab
