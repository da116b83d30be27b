// Every config key, from the tables themselves: what `pitchlab run --keys` prints and
// docs/config.md holds (a test checks that the committed page is the generated one).
#pragma once

#include <string>

#include "experiments/kinds/kind.h"

namespace pitchlab {

// One kind's keys as aligned text (or every kind's, and the shared keys, for null).
std::string KindKeysText(const Kind* kind);
// The whole reference page: the shared keys, then each kind with its shortcut command's
// flags, in Markdown.
std::string ConfigKeysMarkdown();

}  // namespace pitchlab
