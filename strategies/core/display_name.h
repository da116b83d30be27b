// Short names for entrants, as cutechess's `name=`: `principle(name=paper,k1=0.8)` is the
// strategy `principle(k1=0.8)` shown as "paper" in every table, plot and summary. The
// name is no parameter: the registry skips it, so the canonical and resolved specs (the
// run's header, the config hash, every seed) are those of the spec without it, and the
// game is the same game.
#pragma once

#include <string>
#include <string_view>

namespace pitchlab {

inline constexpr std::string_view kDisplayNameKey = "name";

// The spec's top-level name= value, or "" when it has none (or does not parse).
std::string DisplayNameArg(const std::string& spec);
// What tables and plots show for `spec`: its name= value, else the spec itself.
std::string DisplayName(const std::string& spec);
// `spec` without its name= (the spec of the game: what game lines and run headers
// record); `spec` itself, byte for byte, when it has none.
std::string WithoutDisplayName(const std::string& spec);

}  // namespace pitchlab
