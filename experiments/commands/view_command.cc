// Placeholder while the `view` command is being written (replaced by its implementation).
#include <stdexcept>

#include "experiments/commands/commands.h"

namespace pitchlab {

CommandRunner AddViewCommand(CLI::App& app) {
  app.add_subcommand("view", "(in progress)");
  return [] () -> int { throw std::runtime_error("the view command is not built yet"); };
}

}  // namespace pitchlab
