// Current standings of a run in a few words, for the progress line of long runs
// (experiments/run/progress.h): they must fit beside the counts on a 100-column terminal.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiments/run/job.h"
#include "experiments/tournament/encounter_tally.h"

namespace pitchlab {

// From a's side: "W-D-L 5-1-0 91.7%" (score% = (wins + draws / 2) / games); "" before
// the first game.
std::string EncounterStatus(const EncounterTally& t);

// The standings of a tournament so far, at most `max_chars` characters, "" before the
// first game.
//  - one encounter: "a-b W-D-L 5-1-0 91.7%" (a's side; names shortened to fit);
//  - more: entrants by points (wins + draws / 2 over all their games so far), then by
//    fewer games, then by entrant order, as "top: a 7.5/10, b 6/10, +2 more" with as
//    many as fit (points/games; a name cut short ends in '~').
// `tallies[e]` is the tally of `encounters[e]`.
std::string StandingsText(const std::vector<std::string>& entrants,
                          const std::vector<EncounterDef>& encounters,
                          const std::vector<EncounterTally>& tallies,
                          std::size_t max_chars = 45);

// `name` cut to at most `max_chars` characters, ending in '~' when cut.
std::string ShortName(const std::string& name, std::size_t max_chars);

// `name` in at most `max_chars` bytes (at least 5), cut in the middle when longer: its
// head, '~', and its tail, which is what tells two libraries of one folder apart (their
// file names end the spec); never inside a UTF-8 character.
std::string MiddleShortName(const std::string& name, std::size_t max_chars);

// Labels of `names` for a table column of `max_chars`: each MiddleShortName, except
// that names whose shortened labels would look alike are given whole (the column
// widens), so two different entrants never look the same.
std::vector<std::string> DistinctLabels(const std::vector<std::string>& names,
                                        std::size_t max_chars);

}  // namespace pitchlab
