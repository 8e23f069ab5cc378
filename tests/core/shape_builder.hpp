// Test-side construction of hatching shapes and engine runs, without the scene loader.
#pragma once
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "burin/core/engine.hpp"
#include "burin/core/mark.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/shape_view_host.hpp"

namespace burin::test {

// Direction in degrees counter-clockwise as seen on the page (y down), as a structure tensor.
inline core::Tensor tensor_deg(double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  const double x = std::cos(a), y = -std::sin(a);
  return {x * x, x * y, y * y};
}
inline core::Tensor tensor_vec(Vec2 v) {
  const double l = std::hypot(v.x, v.y);
  const double x = v.x / l, y = v.y / l;
  return {x * x, x * y, y * y};
}

inline Polyline rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}
inline Polyline circle(Vec2 c, double r, int n = 96) {
  Polyline p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return p;
}

// A w x h rectangle at the origin, masked by itself, with constant fields.
inline core::HatchingShape rect_shape(double w, double h, int cols, int rows, double spacing,
                                      double width, double degrees) {
  core::HatchingShape s;
  s.name = "test";
  s.bbox = {0, 0, w, h};
  s.cols = cols;
  s.rows = rows;
  s.width = core::ScalarGrid(cols, rows, width);
  s.spacing = core::ScalarGrid(cols, rows, spacing);
  s.direction = core::TensorGrid(cols, rows, tensor_deg(degrees));
  s.mask = {rectangle(0, 0, w, h)};
  return s;
}
inline core::HatchingShape square_shape(double size, int res, double spacing, double width,
                                        double degrees) {
  return rect_shape(size, size, res, res, spacing, width, degrees);
}

// Sets each cell from a function of its centre.
inline void set_directions(core::HatchingShape& s, const std::function<core::Tensor(Vec2)>& f) {
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) s.direction.at(c, r) = f(s.cell_centre(c, r));
}
inline void set_spacing(core::HatchingShape& s, const std::function<double(Vec2)>& f) {
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) s.spacing.at(c, r) = f(s.cell_centre(c, r));
}
inline void set_width(core::HatchingShape& s, const std::function<double(Vec2)>& f) {
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) s.width.at(c, r) = f(s.cell_centre(c, r));
}

struct EngineResult {
  std::vector<core::Mark> marks;
  core::EngineRun run;
  std::size_t bytes = 0;
};

inline void collect_mark(void* context, const core::MarkView& view) {
  static_cast<std::vector<core::Mark>*>(context)->push_back(core::owned_mark(view));
}

// A sink that only counts, for runs that must not allocate (and for benchmarks).
struct MarkTally {
  std::size_t marks = 0, points = 0;
};
inline void tally_mark(void* context, const core::MarkView& view) {
  auto* t = static_cast<MarkTally*>(context);
  ++t->marks;
  t->points += view.count;
}

inline EngineResult run_shape(const core::HatchingShape& shape, const core::EngineOptions& o) {
  EngineResult r;
  r.bytes = core::engine_bytes_needed(shape, o);
  std::unique_ptr<std::byte[]> arena(new std::byte[r.bytes]);
  r.run = core::run_engine(shape, o, arena.get(), r.bytes, core::MarkSink{&collect_mark, &r.marks});
  return r;
}
inline EngineResult run_shape(const core::HatchingShape& shape,
                              core::Seeding seeding = core::Seeding::neighbour, double step = 0) {
  core::EngineOptions o;
  o.seeding = seeding;
  o.step = step;
  return run_shape(shape, o);
}

}  // namespace burin::test
