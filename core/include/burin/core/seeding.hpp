// Where the engine starts streamlines (paper Section 6.2), freestanding: the engine's options
// and the job format (burin/core/job.hpp) name it.
#pragma once

namespace burin::core {

enum class Seeding { grid, line, neighbour };

}  // namespace burin::core
