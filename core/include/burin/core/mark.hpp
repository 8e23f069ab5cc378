// A hatching mark: what the streamline engine emits and what pen planning consumes.
#pragma once
#include <string>
#include <vector>

#include "burin/core/mark_view.hpp"

namespace burin::core {

// Host-side owned mark (downstream of the engine, where allocation is fine).
struct Mark {
  std::string shape;
  int shape_index = 0;
  int pen = 1;
  std::vector<MarkPoint> points;
  // The planner's passes follow the local width, not the widest point (docs/planning.md,
  // "Passes that follow the width"): set on the marks of tone shapes (docs/tone.md).
  bool passes_follow_width = false;
};

// An owned copy of a mark the engine hands to a sink (host side: it allocates).
Mark owned_mark(const MarkView& view);

}  // namespace burin::core
