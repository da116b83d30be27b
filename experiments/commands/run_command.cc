// Placeholder while the `run` command is being written (replaced by its implementation).
#include <stdexcept>

#include "experiments/commands/commands.h"

namespace pitchlab {

CommandRunner AddRunCommand(CLI::App& app) {
  app.add_subcommand("run", "(in progress)");
  return [] () -> int { throw std::runtime_error("the run command is not built yet"); };
}

}  // namespace pitchlab
