// Status codes of the streamline engine, with stable numbers and a description table (as grbl's
// errors.h). The engine never throws; every way a run can end is one of these.
#pragma once
#include <cstdint>

namespace burin::core {

enum class EngineStatus : std::uint8_t {
  ok = 0,
  arena_exhausted = 1,      // the arena given is smaller than bytes_needed()
  too_many_points = 2,      // occupancy / mark point capacity reached
  too_many_seeds = 3,       // seed queue capacity reached (kept for its number: the neighbour
                            // ring now drops candidates instead, EngineRun::neighbours_dropped)
  too_many_marks = 4,       // mark capacity reached
  invalid_shape = 5,        // empty grid, non-positive spacing, bbox of zero size
  sink_stopped = 6,         // the mark sink asked to stop
  mask_too_complex = 7,     // one integration step crosses more mask edges than the engine tracks
  streamline_too_long = 8,  // one streamline outgrew its buffer (bbox perimeter-based bound)
};

// Human-readable description, never null ("unknown status" for numbers not in the table).
const char* describe(EngineStatus status);

}  // namespace burin::core
