// The parts of the experiment-config loader (experiment_config.h) that have files of
// their own: the [match] table and the [sweep] section. Every error is a
// std::invalid_argument starting "FILE:LINE:COLUMN: ".
#pragma once

#include <string>
#include <vector>

#include "base/toml_section.h"
#include "engine/match_config_fields.h"
#include "experiments/config/experiment_config.h"

namespace pitchlab {

// A strategy spec read from `key`, checked against the registry now so that a typo
// stops the run before any game; its relative paths are read from `base_dir` (the
// config's folder, ExperimentConfig::base_dir).
std::string CheckedSpec(const TomlSection& s, const std::string& key,
                        const std::string& spec, const std::string& base_dir);
std::vector<std::string> CheckedSpecs(const TomlSection& s, const std::string& key,
                                      std::size_t min_size, const std::string& base_dir);

// Reads the top level's `minutes` and [match] table (nested tables and dotted keys
// flattened to the table's keys), applies `overrides` over them and sets c.minutes and
// c.match (validated).
void ReadMatch(const TomlSection& top, const ConfigOverrides& overrides,
               ExperimentConfig& c);

// The [sweep] section; parameters named "match.KEY" are match conditions, checked
// against the table (numbers only) and, at every corner of the swept box, by
// ValidateMatchConfig on c.match (so read [match] first).
void ReadSweep(const TomlSection& s, ExperimentConfig& c);

}  // namespace pitchlab
