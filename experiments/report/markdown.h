// Markdown text for summary.md: tables and fixed-format numbers (deterministic text).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pitchlab {

// A GitHub-flavoured Markdown table ('|' in cells escaped).
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);
// "1.23" (two decimals); "n/a" for non-finite or null.
std::string Fixed2(double v);
std::string Fixed2(const nlohmann::ordered_json& v);
// Whether `ci` is a zero-width interval [x, x] (base/interval_text.h).
bool IsZeroSpread(const nlohmann::ordered_json& ci);
// "1.23 [0.98, 1.48]" from a {"mean", "ci95": [lo, hi]} object (MeanJson) or from
// a value and a two-element interval; infinite ends print as "-inf" / "inf"; a
// zero-width interval as "0.00 (every sample alike: no spread to estimate)".
std::string WithInterval(const nlohmann::ordered_json& mean_ci);
std::string WithInterval(const nlohmann::ordered_json& value,
                         const nlohmann::ordered_json& ci);
// WithInterval(obj[key], obj[key + "_ci95"]), "n/a" when the key is absent; when obj
// holds key + "_bound" (a perfect score's one-sided Elo bound, encounter_tally.h), that
// bound: "≥ +137 (one-sided 95%)".
std::string WithIntervalOf(const nlohmann::ordered_json& obj, const std::string& key);

// `v` to `significant` significant digits for reading ("0.7836", "1.323"); the exact
// value stays in the data files.
std::string Rounded(double v, int significant = 4);

}  // namespace pitchlab
