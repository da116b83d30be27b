// Helpers for error messages that say what is allowed: a "did you mean" by edit
// distance and a plain comma-separated list of names.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pitchlab {

// Levenshtein distance (insertions, deletions, substitutions, each of cost 1).
std::size_t EditDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` by edit distance, or "" when none is close enough to
// be a plausible typo (distance at most max(1, size/3), or `word` is a prefix of it).
// Ties go to the earliest candidate, so the answer is deterministic.
std::string ClosestMatch(std::string_view word,
                         const std::vector<std::string>& candidates);

// " did you mean 'x'?" or "" (for appending to a message).
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" (for appending to "...; allowed: a, b").
std::string SuggestionSuffix(std::string_view word,
                             const std::vector<std::string>& candidates);

// `s` in single quotes, for messages: 'x'.
std::string Quote(std::string_view s);

// "a, b, c" (or "(none)" for an empty list).
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace pitchlab
