// Parameter files: `name(params=FILE.toml)` reads parameter values from TOML, the form
// the tuning run writes. A file is either a flat table of `name = value` lines, or has
// a `[params]` table holding them (then every other top-level key is ignored, so a
// tool may keep metadata beside them). Explicit spec arguments override the file. A
// relative FILE is read from the spec's base folder (registry.h): the folder of the
// config that names the spec, or the current directory for one given on the command
// line. The resolver hands this file the path as tried.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "strategies/core/params.h"

namespace pitchlab {

// The largest parameter file read (one is a few hundred bytes; this stops
// params=/dev/zero at once). A folder is an error, not an empty file.
inline constexpr std::size_t kMaxParamsFileBytes = std::size_t{1} << 20;

// Reads `path` and returns the values it sets, each checked against `table` (for the
// strategy `owner`), in the order of the file. Throws std::runtime_error when the file
// cannot be read and std::invalid_argument of the form
//   best.toml:3:6: strategy 'principle': parameter 'k1' must be a number in [0, 1],
//   got 1.5
// for a TOML syntax error, an unknown key (with "did you mean"), a wrong type or a value
// out of range. A nested strategy is a TOML string holding its spec.
std::vector<std::pair<std::string, ParamValue>> LoadParamsFile(const std::string& path,
                                                               std::string_view owner,
                                                               const ParamTable& table);

// The TOML text of `values` as a `[params]` table in their order (doubles always with
// a decimal point or exponent, so they read back as doubles), preceded by a comment
// naming the strategy. LoadParamsFile reads it back to the same values.
std::string FormatParamsToml(const ParamValues& values);

}  // namespace pitchlab
