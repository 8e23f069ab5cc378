// The engine's HatchingShape entry points: a ShapeView over the shape, then the engine proper.
#include <limits>
#include <stdexcept>

#include "burin/core/engine.hpp"
#include "burin/core/shape_view_host.hpp"

namespace burin {

PolylineList HostShapeView::flatten(const std::vector<Polyline>& curves, Flat& flat) {
  for (const Polyline& c : curves) {
    flat.points.insert(flat.points.end(), c.begin(), c.end());
    // Curve ends are 32-bit (as in the job format); no real shape comes near 4 billion points.
    if (flat.points.size() > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("shape curves exceed 2^32 points");
    flat.ends.push_back(static_cast<std::uint32_t>(flat.points.size()));
  }
  return {flat.points.data(), flat.ends.data(), flat.ends.size()};
}

HostShapeView::HostShapeView(const HatchingShape& s) {
  view_.name = s.name.c_str();
  view_.pen = s.pen;
  view_.bbox = s.bbox;
  view_.cols = s.cols;
  view_.rows = s.rows;
  view_.width = {s.width.cols, s.width.rows, s.width.values};
  view_.spacing = {s.spacing.cols, s.spacing.rows, s.spacing.values};
  view_.direction = {s.direction.cols, s.direction.rows, s.direction.values};
  view_.mask = flatten(s.mask, mask_);
  view_.barriers = flatten(s.barriers, barriers_);
  view_.step = s.step;
}

std::size_t engine_bytes_needed(const HatchingShape& shape, const EngineOptions& options) {
  const HostShapeView v(shape);
  return engine_bytes_needed(v.view(), options);
}

EngineRun run_engine(const HatchingShape& shape, const EngineOptions& options, void* arena,
                     std::size_t arena_bytes, const MarkSink& sink) {
  const HostShapeView v(shape);
  return run_engine(v.view(), options, arena, arena_bytes, sink);
}

double engine_step(const HatchingShape& shape, const EngineOptions& options) {
  const HostShapeView v(shape);
  return engine_step(v.view(), options);
}

}  // namespace burin
