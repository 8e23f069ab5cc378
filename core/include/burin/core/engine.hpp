// The streamline engine (paper Section 6): one hatching shape in, marks out through a MarkSink.
// All working memory comes from one caller-owned arena of engine_bytes_needed() bytes; while it
// runs the engine allocates nothing and throws nothing. Built with -fno-exceptions -fno-rtti.
#pragma once
#include <cstddef>

#include "burin/core/engine_status.hpp"
#include "burin/core/mark_view.hpp"
#include "burin/core/seeding.hpp"
#include "burin/core/shape_view.hpp"

namespace burin::core {

// Capacities of the engine's fixed structures, each a cap on the bound make_plan derives from
// the shape (0 = that bound). A run whose every high-water mark stays within these caps takes
// exactly the path it takes under the bounds, so caps measured by a run of the same shape and
// options (measured_sizes(), what `burin pack` sends the firmware) give the same marks in far
// less memory. Smaller caps than that are defined behaviour too: a full point pool, run pool or
// streamline window ends the run with a status, a full neighbour ring drops candidates
// (counted), a full secondary ring drops seeds, bins too small for the shape's curves are
// arena_exhausted.
struct EngineSizes {
  std::size_t points = 0;      // occupancy points
  std::size_t runs = 0;        // occupancy runs
  std::size_t neighbours = 0;  // neighbour candidates queued at once (a ring)
  std::size_t secondary = 0;   // secondary seeds queued at once (a ring)
  // Slots of the streamline buffer below and above the seed (arc points and width jumps
  // included): a window of the buffer make_plan sizes, whose geometry the decisions keep.
  std::size_t line_below = 0, line_above = 0;
  std::size_t barrier_entries = 0;  // collider bin entries (barriers that stop marks)
  std::size_t field_entries = 0;    // bin entries of barriers that only split fields
  std::size_t mask_entries = 0;     // mask-edge bin entries
};

struct EngineOptions {
  Seeding seeding = Seeding::neighbour;
  double step = 0;           // mm; 0 = the shape's step, or its smallest spacing when that is 0 too
  int shape_index = 0;       // copied into every MarkView
  bool clip_to_mask = true;  // false only for tests that inspect raw streamlines
  EngineSizes sizes;         // caps on the shape's bounds (measured, or smaller for tests)
};

struct EngineRun {
  EngineStatus status = EngineStatus::ok;
  std::size_t marks = 0;                  // marks emitted (pieces after clipping to the mask)
  std::size_t points = 0;                 // points emitted
  std::size_t streamlines = 0;            // streamlines accepted (before clipping)
  std::size_t seeds_tried = 0;            // seeds popped from all queues
  std::size_t secondary_streamlines = 0;  // accepted streamlines grown from secondary seeds
  std::size_t critical_points = 0;        // of the direction field, seeded around (docs/engine.md)
  std::size_t arena_used = 0;             // bytes of the arena actually carved
  // High-water marks of the fixed-capacity structures against their capacities (make_plan),
  // the figures their sizing is argued from (docs/firmware.md).
  std::size_t point_capacity = 0, peak_points = 0;  // occupancy points stored
  std::size_t peak_runs = 0;                        // occupancy runs (capacity: points)
  std::size_t line_capacity = 0, peak_line = 0;     // points of one streamline, one direction
  std::size_t neighbour_capacity = 0, peak_neighbours = 0;  // neighbour candidates queued
  std::size_t neighbours_dropped = 0;  // candidates a full neighbour ring refused (none lost
                                       // cover: grid seeding follows; see seeding.cpp)
  // What a capped run needs to take this run's path (the other high-water marks of
  // EngineSizes): secondary seeds queued, the streamline buffer's slots used below and above
  // the seed, bin entries filled.
  std::size_t peak_secondary = 0;
  std::size_t peak_below = 0, peak_above = 0;
  std::size_t barrier_entries = 0, field_entries = 0, mask_entries = 0;
};

// Caps for a run of the same shape and options that takes `run`'s path: each of its high-water
// marks with a margin (a sixteenth and 8), so that a receiver whose libm rounds a last bit
// differently still has room. `run` must have ended ok.
EngineSizes measured_sizes(const EngineRun& run);

// Exact number of arena bytes run_engine() carves for this shape and these options;
// 0 when the shape is invalid (run_engine then reports invalid_shape).
std::size_t engine_bytes_needed(const ShapeView& shape, const EngineOptions& options);

// Hatches one shape. `arena` must be at least engine_bytes_needed() bytes (any alignment; the
// engine aligns inside it). Marks are handed to `sink` as they are finished.
EngineRun run_engine(const ShapeView& shape, const EngineOptions& options, void* arena,
                     std::size_t arena_bytes, const MarkSink& sink);

// The integration step the engine will use (mm): options.step, else shape.step, else the
// smallest spacing value of the field.
double engine_step(const ShapeView& shape, const EngineOptions& options);

}  // namespace burin::core
