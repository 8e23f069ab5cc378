// Building a ShapeView over an owned HatchingShape on the host: the curves are flattened into
// arrays this object owns, the grids are viewed in place (the shape must outlive the view);
// and the engine's entry points over such a shape.
#pragma once
#include <cstdint>
#include <vector>

#include "burin/core/engine.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/shape_view.hpp"

namespace burin::core {

class HostShapeView {
 public:
  explicit HostShapeView(const HatchingShape& shape);
  HostShapeView(const HostShapeView&) = delete;
  HostShapeView& operator=(const HostShapeView&) = delete;
  const ShapeView& view() const { return view_; }

 private:
  struct Flat {
    std::vector<Vec2> points;
    std::vector<std::uint32_t> ends;
  };
  static PolylineList flatten(const std::vector<Polyline>& curves, Flat& flat);
  Flat mask_, barriers_;
  ShapeView view_;
};

// Host-side forms over an owned HatchingShape (core/src/engine_host.cpp): they build the view
// (copying the curves into flat arrays, which allocates) before the engine starts.
std::size_t engine_bytes_needed(const HatchingShape& shape, const EngineOptions& options);
EngineRun run_engine(const HatchingShape& shape, const EngineOptions& options, void* arena,
                     std::size_t arena_bytes, const MarkSink& sink);
double engine_step(const HatchingShape& shape, const EngineOptions& options);

}  // namespace burin::core
