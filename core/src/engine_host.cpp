// The engine's HatchingShape entry points: a ShapeView over the shape, then the engine proper.
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "burin/core/engine.hpp"
#include "burin/core/shape_view_host.hpp"

namespace burin::core {

namespace {
GridValues doubles(const double* values, std::size_t stride, std::size_t count) {
  GridValues g;
  g.f64 = count > 0 ? values : nullptr;
  g.stride = stride;
  g.count = count;
  return g;
}
}  // namespace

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
  view_.width = doubles(s.width.values.data(), 1, s.width.values.size());
  view_.spacing = doubles(s.spacing.values.data(), 1, s.spacing.values.size());
  // The tensors' three channels, each a stride-3 view of the interleaved doubles.
  static_assert(sizeof(Tensor) == 3 * sizeof(double) && offsetof(Tensor, yy) == 16);
  const double* t = reinterpret_cast<const double*>(s.direction.values.data());
  const std::size_t n = s.direction.values.size();
  view_.direction = {doubles(t, 3, n), doubles(t + 1, 3, n), doubles(t + 2, 3, n)};
  view_.choppiness = doubles(s.choppiness.values.data(), 1, s.choppiness.values.size());
  view_.opacity = doubles(s.opacity.values.data(), 1, s.opacity.values.size());
  view_.mask = flatten(s.mask, mask_);
  view_.barriers = flatten(s.barriers, barriers_);
  // Roles only where one differs from the paper's barrier: ordinary scenes keep their view.
  for (const BarrierRole& r : s.barrier_roles)
    if (!r.ordinary() && s.barrier_roles.size() == s.barriers.size())
      view_.barrier_roles = s.barrier_roles.data();
  view_.step = s.step;
  view_.passes_follow_width = s.passes_follow_width;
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

}  // namespace burin::core
