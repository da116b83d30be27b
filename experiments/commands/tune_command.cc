// Placeholder while the `tune` command is being written (replaced by its implementation).
#include <stdexcept>

#include "experiments/commands/commands.h"

namespace pitchlab {

CommandRunner AddTuneCommand(CLI::App& app) {
  app.add_subcommand("tune", "(in progress)");
  return [] () -> int { throw std::runtime_error("the tune command is not built yet"); };
}

}  // namespace pitchlab
