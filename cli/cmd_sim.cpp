#include "commands.hpp"

namespace burin::cli {

// Skeleton: filled in by the issue that owns this command.
void add_sim_commands(CLI::App& /*app*/) {}

}  // namespace burin::cli
