// The streamline engine (paper Section 6): one hatching shape in, marks out through a MarkSink.
// All working memory comes from one caller-owned arena of engine_bytes_needed() bytes; while it
// runs the engine allocates nothing and throws nothing. Built with -fno-exceptions -fno-rtti.
#pragma once
#include <cstddef>

#include "burin/core/engine_status.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/mark.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/shape_view.hpp"

namespace burin {

struct EngineOptions {
  Seeding seeding = Seeding::neighbour;
  double step = 0;           // mm; 0 = the shape's step, or its smallest spacing when that is 0 too
  int shape_index = 0;       // copied into every MarkView
  bool clip_to_mask = true;  // false only for tests that inspect raw streamlines
  std::size_t max_points = 0;      // 0 = sized from the shape; a smaller cap (tests) ends the run
                                   // with too_many_points when reached
  std::size_t max_neighbours = 0;  // 0 = sized from the shape; a smaller ring (tests) drops
                                   // more candidates (EngineRun::neighbours_dropped)
};

struct EngineRun {
  EngineStatus status = EngineStatus::ok;
  std::size_t marks = 0;                  // marks emitted (pieces after clipping to the mask)
  std::size_t points = 0;                 // points emitted
  std::size_t streamlines = 0;            // streamlines accepted (before clipping)
  std::size_t seeds_tried = 0;            // seeds popped from all queues
  std::size_t secondary_streamlines = 0;  // accepted streamlines grown from secondary seeds
  std::size_t arena_used = 0;             // bytes of the arena actually carved
  // High-water marks of the fixed-capacity structures against their capacities (make_plan),
  // the figures their sizing is argued from (docs/firmware.md).
  std::size_t point_capacity = 0, peak_points = 0;  // occupancy points stored
  std::size_t peak_runs = 0;                        // occupancy runs (capacity: points)
  std::size_t line_capacity = 0, peak_line = 0;     // points of one streamline, one direction
  std::size_t neighbour_capacity = 0, peak_neighbours = 0;  // neighbour candidates queued
  std::size_t neighbours_dropped = 0;  // candidates a full neighbour ring refused (none lost
                                       // cover: grid seeding follows; see seeding.cpp)
};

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

// Host-side forms over an owned HatchingShape (core/src/engine_host.cpp): they build the view
// (copying the curves into flat arrays, which allocates) before the engine starts.
std::size_t engine_bytes_needed(const HatchingShape& shape, const EngineOptions& options);
EngineRun run_engine(const HatchingShape& shape, const EngineOptions& options, void* arena,
                     std::size_t arena_bytes, const MarkSink& sink);
double engine_step(const HatchingShape& shape, const EngineOptions& options);

}  // namespace burin
