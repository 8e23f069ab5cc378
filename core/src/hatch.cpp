// hatch_scene(): the host side of the engine. One arena per shape, sized by
// engine_bytes_needed() and allocated once; marks are copied out of the sink into owned Marks.
#include "burin/core/hatch.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <new>
#include <stdexcept>

#include "burin/core/arena_buffer.hpp"
#include "burin/core/engine.hpp"
#include "burin/core/ink_width.hpp"
#include "burin/core/shape_view_host.hpp"

namespace burin::core {

namespace {
constexpr std::size_t kArenaLimit = std::size_t(2) << 30;  // 2 GiB per shape

void collect(void* context, const MarkView& view) {
  static_cast<std::vector<Mark>*>(context)->push_back(owned_mark(view));
}

std::string shape_label(const HatchingShape& shape, std::size_t index) {
  return "shape " + std::to_string(index) + (shape.name.empty() ? "" : " (\"" + shape.name + "\")");
}

std::string count_text(double n) {
  char b[32];
  std::snprintf(b, sizeof b, n < 1e6 ? "%.0f" : "%.2g", n);
  return b;
}

// What the engine's memory grows with, so the user knows which one to change: the mark points
// (bbox area / (spacing x step)), the mask and barrier segments, the field grid.
std::string memory_drivers(const HatchingShape& s, double step) {
  double spacing = 0;
  for (double v : s.spacing.values) spacing = spacing == 0 ? v : std::min(spacing, v);
  if (step <= 0) step = s.step > 0 ? s.step : spacing;
  const double points =
      spacing > 0 && step > 0 ? s.bbox.width() * s.bbox.height() / (spacing * step) : 0;
  std::size_t mask = 0, barrier = 0;
  for (const Polyline& p : s.mask) mask += p.size();
  for (const Polyline& p : s.barriers) barrier += p.size();
  const double cells = double(s.cols) * double(s.rows);
  const double parts[] = {points, double(mask), double(barrier), cells};
  const char* advice[] = {"a larger spacing or step, or a smaller shape", "a simpler mask",
                          "simpler barriers", "a coarser resolution"};
  std::size_t largest = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (parts[k] > parts[largest]) largest = k;
  return " (" + count_text(points) + " mark points over " + count_text(s.bbox.width()) + " x " +
         count_text(s.bbox.height()) + " mm, " + count_text(double(mask)) + " mask and " +
         count_text(double(barrier)) + " barrier points, " + count_text(cells) +
         " field cells); use " + advice[largest];
}
}  // namespace

Mark owned_mark(const MarkView& view) {
  Mark m;
  m.shape = view.shape;
  m.shape_index = view.shape_index;
  m.pen = view.pen;
  m.points.assign(view.points, view.points + view.count);
  for (MarkPoint& p : m.points) p.width = ink_width(p.width);
  return m;
}

std::vector<Mark> hatch_scene(const Scene& scene, const HatchOptions& options, HatchStats* stats,
                              const HatchProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Mark> marks;
  HatchStats total;
  for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
    const HatchingShape& shape = scene.shapes[i];
    // Loaded shapes always have mask curves; none left means shapes above cover it completely
    // (resolve_occlusion), while the engine would read "no mask" as "the whole bbox".
    if (shape.mask.empty()) {
      if (progress) progress(i + 1, marks.size());
      continue;
    }
    EngineOptions eo;
    eo.seeding = options.seeding;
    eo.step = options.step;
    eo.shape_index = static_cast<int>(i);
    const std::size_t bytes = engine_bytes_needed(shape, eo);
    if (bytes == 0)
      throw std::runtime_error(shape_label(shape, i) + ": " +
                               describe(EngineStatus::invalid_shape));
    if (bytes > kArenaLimit)
      throw std::runtime_error(shape_label(shape, i) + ": the engine would need " +
                               std::to_string(bytes >> 20) + " MiB, over the 2048 MiB limit" +
                               memory_drivers(shape, eo.step));
    ArenaBuffer arena;
    try {
      arena = ArenaBuffer(bytes);
    } catch (const std::bad_alloc&) {
      throw std::runtime_error(shape_label(shape, i) + ": could not reserve " +
                               std::to_string(bytes >> 20) + " MiB for the engine");
    }
    MarkSink sink{&collect, &marks};
    const std::size_t first = marks.size();
    const EngineRun run = run_engine(shape, eo, arena.data(), bytes, sink);
    if (run.status != EngineStatus::ok)
      throw std::runtime_error(shape_label(shape, i) + ": " + describe(run.status));
    for (std::size_t m = first; m < marks.size(); ++m)
      marks[m].passes_follow_width = shape.passes_follow_width;
    total.marks += run.marks;
    total.points += run.points;
    total.arena_bytes = std::max(total.arena_bytes, bytes);
    for (auto [sum, part] : {std::pair{&total.point_capacity, run.point_capacity},
                             {&total.peak_points, run.peak_points},
                             {&total.peak_runs, run.peak_runs},
                             {&total.line_capacity, run.line_capacity},
                             {&total.peak_line, run.peak_line},
                             {&total.neighbour_capacity, run.neighbour_capacity},
                             {&total.peak_neighbours, run.peak_neighbours}})
      *sum = std::max(*sum, part);
    total.neighbours_dropped += run.neighbours_dropped;
    total.critical_points += run.critical_points;
    if (progress) progress(i + 1, marks.size());
  }
  // Pen lines (an SVG's strokes) after the hatching: one mark each at the stroke's width, so the
  // planner draws them with the same passes, caps and joins as a mark of that width.
  for (std::size_t k = 0; k < scene.lines.size(); ++k) {
    const PenLine& line = scene.lines[k];
    Mark m;
    m.shape = line.name;
    m.shape_index = static_cast<int>(scene.shapes.size() + k);
    m.pen = line.pen;
    for (Vec2 p : line.points) m.points.push_back({p.x, p.y, line.width});
    total.marks += 1;
    total.points += m.points.size();
    marks.push_back(std::move(m));
  }
  total.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (stats != nullptr) *stats = total;
  return marks;
}

}  // namespace burin::core
