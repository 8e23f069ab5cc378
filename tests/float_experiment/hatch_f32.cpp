// The float side: copies the neutral shape into float arrays and runs the engine on them.
#include "burin/core/engine.hpp"
#include "neutral.hpp"

int hatch_f32(const NeutralShape& n, NeutralEmit emit, void* context) {
  using namespace burin_f32;
  const std::size_t cells = std::size_t(n.cols) * std::size_t(n.rows);
  std::vector<float> width(n.width, n.width + cells), spacing(n.spacing, n.spacing + cells);
  std::vector<Tensor> tensors(cells);
  for (std::size_t i = 0; i < cells; ++i)
    tensors[i] = {float(n.tensors[3 * i]), float(n.tensors[3 * i + 1]),
                  float(n.tensors[3 * i + 2])};
  auto points = [](const f64_t* p, const std::uint32_t* ends, std::uint32_t curves) {
    std::vector<Vec2> v(curves ? ends[curves - 1] : 0);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = {float(p[2 * i]), float(p[2 * i + 1])};
    return v;
  };
  const std::vector<Vec2> mask = points(n.mask_points, n.mask_ends, n.mask_curves);
  const std::vector<Vec2> barriers = points(n.barrier_points, n.barrier_ends, n.barrier_curves);
  ShapeView v;
  v.name = n.name;
  v.pen = n.pen;
  v.bbox = {float(n.bbox[0]), float(n.bbox[1]), float(n.bbox[2]), float(n.bbox[3])};
  v.cols = n.cols;
  v.rows = n.rows;
  auto grid = [](const auto* p, std::size_t stride, std::size_t count) {
    GridValues g;
    g.f64 = p;
    g.stride = stride;
    g.count = count;
    return g;
  };
  v.width = grid(width.data(), 1, cells);
  v.spacing = grid(spacing.data(), 1, cells);
  v.direction = {grid(&tensors.data()->xx, 3, cells), grid(&tensors.data()->xy, 3, cells),
                 grid(&tensors.data()->yy, 3, cells)};
  v.mask = {mask.data(), n.mask_ends, n.mask_curves};
  v.barriers = {barriers.data(), n.barrier_ends, n.barrier_curves};
  v.step = float(n.step);
  EngineOptions eo;
  eo.seeding = static_cast<Seeding>(n.seeding);
  std::vector<std::uint8_t> arena(engine_bytes_needed(v, eo));
  struct Ctx {
    NeutralEmit emit;
    void* context;
  } ctx{emit, context};
  MarkSink sink{[](void* c, const MarkView& m) {
                  auto* x = static_cast<Ctx*>(c);
                  std::vector<f64_t> xyw;
                  for (std::size_t i = 0; i < m.count; ++i)
                    xyw.insert(xyw.end(), {m.points[i].x, m.points[i].y, m.points[i].width});
                  x->emit(x->context, xyw.data(), m.count);
                },
                &ctx};
  return int(run_engine(v, eo, arena.data(), arena.size(), sink).status);
}
