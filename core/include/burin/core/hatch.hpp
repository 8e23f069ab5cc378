// Host-side convenience around the streamline engine: hatch a whole scene into owned marks.
// The engine itself (burin/core/engine.hpp) is allocation-free and streams marks to a MarkSink.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "burin/core/mark.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/seeding.hpp"

namespace burin::core {

struct HatchOptions {
  Seeding seeding = Seeding::neighbour;  // the best-measured one is the default
  double step = 0;                       // mm; 0 = per shape (its "step" or smallest spacing)
};

struct HatchStats {
  std::size_t marks = 0;
  std::size_t points = 0;
  std::size_t arena_bytes = 0;  // largest arena used by one shape
  double milliseconds = 0;
  // Per field the largest over the shapes: high-water marks and capacities (EngineRun).
  std::size_t point_capacity = 0, peak_points = 0, peak_runs = 0;
  std::size_t line_capacity = 0, peak_line = 0;
  std::size_t neighbour_capacity = 0, peak_neighbours = 0, neighbours_dropped = 0;
  std::size_t critical_points = 0;  // of the direction fields, all shapes (docs/engine.md)
};

// Called after each shape with the shapes done and the marks collected so far (progress bars).
using HatchProgress = std::function<void(std::size_t shapes_done, std::size_t marks)>;

// Hatches every shape in scene order, then appends the scene's pen lines as marks of their
// width (shape_index = shapes + line index); a shape without mask curves (covered completely by the
// shapes above it, resolve_occlusion) gets no marks. On an engine status other than ok, throws
// std::runtime_error naming the shape and the status description.
std::vector<Mark> hatch_scene(const Scene& scene, const HatchOptions& options,
                              HatchStats* stats = nullptr, const HatchProgress& progress = {});

}  // namespace burin::core
