#include "commands.hpp"

namespace burin::cli {

// Skeleton: filled in by the issue that owns this command.
void add_hatch_command(CLI::App& /*app*/) {}

}  // namespace burin::cli
