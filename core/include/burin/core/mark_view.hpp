// What the streamline engine emits, freestanding: a borrowed view of each mark and the sink it
// is handed to (the host's owned Mark is in burin/core/mark.hpp).
#pragma once
#include <cstddef>

namespace burin::core {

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

}  // namespace burin::core
