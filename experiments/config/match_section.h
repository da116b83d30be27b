// The match conditions of a run: the config's [match] table and the command line's
// `--match KEY=VALUE` flags, both settings of the match-condition table
// (engine/match_config_fields.h: `pitchlab conditions` lists it), e.g. [match]
// field = "vsss", camera.position_noise = 0.002 (or a [match.camera] table), or
// `--match camera.position_noise=0.002`. The preset first, then explicit field.* keys.
//
// The match length has one unit wherever a user gives it: `minutes`, the whole match
// (two equal halves) -- the config's top-level key, `--minutes`, Python's minutes=. The
// engine's half_duration (seconds per half) is minutes * 30, recorded in every header and
// never set directly: [match] half_duration and --match half_duration=... are refused
// with a message naming minutes.
#pragma once

#include <string>
#include <vector>

#include "base/toml_section.h"
#include "engine/match_config.h"
#include "engine/match_config_fields.h"

namespace pitchlab {

// The flags as checked settings. Throws std::invalid_argument naming the flag:
// "--match camera.position_noise=0.5: match condition 'camera.position_noise' must be
// a number in [0, 0.1] (m), got 0.5".
std::vector<MatchSetting> ParseMatchFlags(const std::vector<std::string>& flags);

struct MatchSection {
  double minutes = 10.0;
  MatchConfig match;
};

// The root table's `minutes` (in [0.01, 120]) and [match] table (nested tables and
// dotted keys flattened), then the flags over them, then `minutes_override` (> 0: the
// command line's --minutes) over the file's minutes; validated. Errors start
// "FILE:LINE:COLUMN: ", or name the flag.
MatchSection ReadMatchSection(const TomlSection& top,
                              const std::vector<std::string>& flags,
                              double minutes_override);

}  // namespace pitchlab
