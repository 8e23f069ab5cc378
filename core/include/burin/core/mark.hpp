// A hatching mark: what the streamline engine emits and what pen planning consumes.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace burin {

struct MarkPoint {
  double x = 0;      // mm, scene coordinates
  double y = 0;      // mm
  double width = 0;  // mm, width field x taper at this spine point (0 at a tapered tip)
};

// Borrowed view handed to a sink while the engine runs; valid only during the call.
struct MarkView {
  const char* shape = nullptr;  // the shape's name
  int shape_index = 0;          // index of the shape in the scene
  int pen = 1;
  const MarkPoint* points = nullptr;
  std::size_t count = 0;
};

// The engine's output channel: a plain function pointer plus context, so emitting needs no heap.
struct MarkSink {
  void (*emit)(void* context, const MarkView& mark) = nullptr;
  void* context = nullptr;
};

// Host-side owned mark (downstream of the engine, where allocation is fine).
struct Mark {
  std::string shape;
  int shape_index = 0;
  int pen = 1;
  std::vector<MarkPoint> points;
};

// An owned copy of a mark the engine hands to a sink (host side: it allocates).
Mark owned_mark(const MarkView& view);

}  // namespace burin
