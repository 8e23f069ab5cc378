// Plan, memory layout and the run loop of the streamline engine.
#include <algorithm>
#include <cmath>

#include "burin/core/dead_grid.hpp"
#include "engine_internal.hpp"

namespace burin::core {

double engine_step(const ShapeView& shape, const EngineOptions& options) {
  if (options.step > 0) return options.step;
  if (shape.step > 0) return shape.step;
  double lo = 0;
  for (std::size_t i = 0; i < shape.spacing.size(); ++i) {
    const double s = shape.spacing[i];
    if (s > 0 && (lo == 0 || s < lo)) lo = s;
  }
  return lo;
}

namespace engine {

namespace {
constexpr double kMaxCount = 1e12;  // beyond this a capacity is absurd; bytes_needed says so

std::size_t to_count(double v) {
  return static_cast<std::size_t>(std::min(std::ceil(v), kMaxCount));
}

// The shape's bound, or a smaller cap (0: none).
std::size_t capped(std::size_t bound, std::size_t cap) {
  return cap > 0 && cap < bound ? cap : bound;
}

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// The segments of the barriers that stop streamlines (stopping true) or of those that only
// split fields; f(a, b, role).
template <class F>
void for_each_barrier_segment(const ShapeView& shape, bool stopping, F&& f) {
  for (std::size_t k = 0; k < shape.barriers.size(); ++k) {
    const BarrierRole role = shape.barrier_role(k);
    if (role.stops() != stopping) continue;
    const std::span<const Vec2> b = shape.barriers[k];
    for (std::size_t i = 1; i < b.size(); ++i)
      if (!(b[i - 1] == b[i]) && finite(b[i - 1]) && finite(b[i])) f(b[i - 1], b[i], role);
  }
}
}  // namespace

bool make_plan(const ShapeView& s, const EngineOptions& options, Plan& plan) {
  const std::size_t cells = std::size_t(std::max(s.cols, 0)) * std::size_t(std::max(s.rows, 0));
  const double W = s.bbox.width(), H = s.bbox.height();
  if (s.cols <= 0 || s.rows <= 0 || !(W > 0) || !(H > 0) || !std::isfinite(W) ||
      !std::isfinite(H) || s.width.size() != cells || s.spacing.size() != cells ||
      s.direction.size() != cells)
    return false;
  plan = Plan{};
  plan.cells = cells;
  plan.min_spacing = s.spacing[0];
  plan.max_spacing = s.spacing[0];
  for (std::size_t i = 0; i < cells; ++i) {
    const double v = s.spacing[i];
    if (!(v > 0) || !std::isfinite(v)) return false;
    plan.min_spacing = std::min(plan.min_spacing, v);
    plan.max_spacing = std::max(plan.max_spacing, v);
  }
  for (std::size_t i = 0; i < cells; ++i)
    if (!std::isfinite(s.width[i])) return false;
  plan.constant_spacing = plan.min_spacing == plan.max_spacing;
  plan.step = engine_step(s, options);
  if (!(plan.step > 0) || !std::isfinite(plan.step)) return false;

  // Points of different streamlines stay more than d_test apart, so streamlines pack at most
  // like strips d_test wide; 1.5x covers tapered ends and short pieces near barriers.
  const double dtest = 0.5 * plan.min_spacing;
  const double strips = (W + 2 * dtest) * (H + 2 * dtest) / (dtest * plan.step);
  const std::size_t point_bound = std::min(to_count(1.5 * strips + 1024), Occupancy::kMaxPoints);
  // Capacities derived from the point bound (the streamline buffer, the neighbour ring) take
  // the bound itself, never a cap: their sizes steer decisions (see line_lo below).
  const EngineSizes& cap = options.sizes;
  plan.point_capacity = capped(point_bound, cap.points);
  // Every point may start a run of its own (the step equals the cell).
  plan.run_capacity = std::min(capped(point_bound, cap.runs), plan.point_capacity);
  plan.line_capacity = std::min(point_bound, to_count(8 * (W + H) / plan.step + 64));
  // The decisions that depend on the buffer's size (trace's length limit, where slot_in finds
  // room) keep the whole buffer's geometry; a cap carves only the window a run used of it.
  plan.line_lo = plan.line_capacity - capped(plan.line_capacity, cap.line_below);
  plan.line_hi = plan.line_capacity + capped(plan.line_capacity, cap.line_above);
  // Every stored point may queue two candidates, but the queue is a ring: candidates leave it
  // as fast as streamlines grow. Its measured high-water is at most 0.24 of the point
  // capacity over the example scenes (fig12-radial-direction; docs/firmware.md), so half the
  // point capacity keeps twice that in reserve; beyond it candidates are dropped (counted).
  if (options.seeding == Seeding::neighbour)
    plan.neighbour_capacity = capped(point_bound / 2 + 16, cap.neighbours);
  if (options.seeding == Seeding::line)
    plan.line_seed_capacity = 2 * to_count(std::hypot(W, H) / plan.min_spacing) + 3;

  std::size_t dda = 0;
  SegmentGrid probe;
  probe.set_geometry(s.bbox.x0, s.bbox.y0, s.cell_w(), s.cell_h(), s.cols, s.rows);
  for_each_barrier_segment(s, true, [&](Vec2 a, Vec2 b, const BarrierRole& role) {
    ++plan.barrier_segments;
    plan.barrier_entries += probe.entries_bound(a, b);
    dda += probe.entries_bound(a, b) / 9;
    plan.tapers = plan.tapers || role.taper > 0;
  });
  plan.barrier_entries = capped(plan.barrier_entries, cap.barrier_entries);
  if (plan.barrier_segments > 0) plan.secondary_capacity = capped(4 * dda + 16, cap.secondary);
  for_each_barrier_segment(s, false, [&](Vec2 a, Vec2 b, const BarrierRole&) {
    ++plan.field_segments;
    plan.field_entries += probe.entries_bound(a, b);
  });
  plan.field_entries = capped(plan.field_entries, cap.field_entries);
  return true;
}

void Engine::set_geometry() {
  const BBox& b = shape_.bbox;
  barrier_grid_.set_geometry(b.x0, b.y0, shape_.cell_w(), shape_.cell_h(), shape_.cols,
                             shape_.rows);
  field_grid_.set_geometry(b.x0, b.y0, shape_.cell_w(), shape_.cell_h(), shape_.cols, shape_.rows);
  occupancy_.set_geometry(b.x0, b.y0, b.width(), b.height(), plan_.min_spacing);
  mask_.set_geometry(b.x0, b.y0, occupancy_.cell(), occupancy_.cols(), occupancy_.rows());
}

void Engine::carve(Carver& carver) {
  const bool barriers = plan_.barrier_segments > 0;
  dead_ = barriers ? carver.take<std::uint8_t>(plan_.cells) : nullptr;
  secondary_per_cell_ = barriers ? carver.take<std::uint8_t>(plan_.cells) : nullptr;
  barrier_segments_ = carver.take<Segment>(plan_.barrier_segments);
  // Without barriers the collider grid is never asked (barriers() is null): no bins at all.
  if (barriers) barrier_grid_.carve(carver, plan_.barrier_entries, plan_.barrier_segments);
  // Only shapes with barriers of their own kinds carve these: the paper's keep their layout.
  if (plan_.tapers) barrier_tapers_ = carver.take<double>(plan_.barrier_segments);
  if (plan_.field_segments > 0) {
    field_segments_ = carver.take<Segment>(plan_.field_segments);
    field_bits_ = carver.take<std::uint8_t>(plan_.field_segments);
    field_grid_.carve(carver, plan_.field_entries, plan_.field_segments);
  }
  mask_.carve(carver, shape_, capped(mask_.entries_bound(shape_), options_.sizes.mask_entries));
  occupancy_.carve(carver, plan_.point_capacity, plan_.run_capacity);
  const std::size_t buffer = plan_.line_hi - plan_.line_lo + 1;
  points_ = carver.take<MarkPoint>(buffer);
  spacing_ = carver.take<double>(buffer);
  dirs_ = carver.take<Vec2>(buffer);
  origin_ = plan_.line_capacity - plan_.line_lo;
  top_ = plan_.line_hi - plan_.line_lo;
  neighbours_.reset(carver.take<Candidate>(plan_.neighbour_capacity), plan_.neighbour_capacity);
  line_seeds_.reset(carver.take<Vec2>(plan_.line_seed_capacity), plan_.line_seed_capacity);
  secondary_ = carver.take<SecondarySeed>(plan_.secondary_capacity);
}

bool Engine::build() {
  std::size_t n = 0;
  for_each_barrier_segment(shape_, true, [&](Vec2 a, Vec2 b, const BarrierRole& role) {
    if (barrier_tapers_ != nullptr) barrier_tapers_[n] = role.taper;
    barrier_segments_[n++] = {a, b};
  });
  if (barriers() != nullptr && !barrier_grid_.build(barrier_segments_, n)) return false;
  std::size_t nf = 0;
  for_each_barrier_segment(shape_, false, [&](Vec2 a, Vec2 b, const BarrierRole& role) {
    field_bits_[nf] = role.flags & kSplitsAll;
    field_segments_[nf++] = {a, b};
  });
  if (nf > 0 && !field_grid_.build(field_segments_, nf)) return false;
  if (dead_ != nullptr) {
    for (std::size_t i = 0; i < plan_.cells; ++i) dead_[i] = secondary_per_cell_[i] = 0;
    for (std::size_t i = 0; i < n; ++i)
      dda_cells(barrier_segments_[i].a, barrier_segments_[i].b, shape_.bbox, shape_.cols,
                shape_.rows, [&](int c, int r) {
                  dead_[std::size_t(r) * std::size_t(shape_.cols) + std::size_t(c)] = 1;
                });
  }
  sampler_.init(shape_, dead_, barriers(), field_barriers(), field_bits_);
  if (!mask_.build(shape_)) return false;
  occupancy_.clear();
  // Neighbour seeding only needs the grid to find leftover gaps: a vertex spacing of a quarter
  // of the smallest spacing finds every gap whose free disc exceeds d_sep by 0.18 d_sep, at a
  // fraction of the cost when the step is much finer than the spacing. grid and line keep the
  // paper's finest grid (cell = step).
  const double finest = options_.seeding == Seeding::neighbour
                            ? std::max(plan_.step, 0.25 * plan_.min_spacing)
                            : plan_.step;
  grid_seeds_.init(shape_.bbox, finest);
  find_critical_points();
  if (options_.seeding == Seeding::line) build_line_seeds();
  return true;
}

EngineRun Engine::stats() const {
  EngineRun r = stats_;
  r.point_capacity = occupancy_.capacity();
  r.peak_points = occupancy_.peak_points();
  r.peak_runs = occupancy_.peak_runs();
  r.line_capacity = plan_.line_capacity;
  r.peak_line = occupancy_.peak_line();
  r.neighbour_capacity = neighbours_.capacity();
  r.peak_neighbours = neighbours_.high_water();
  r.peak_secondary = peak_secondary_;
  // Slots used, counted from the seed in the whole buffer's geometry.
  if (lowest_ <= highest_) {
    r.peak_below = origin_ - lowest_;
    r.peak_above = highest_ - origin_;
  }
  r.barrier_entries = barriers() != nullptr ? barrier_grid_.entries() : 0;
  r.field_entries = field_barriers() != nullptr ? field_grid_.entries() : 0;
  r.mask_entries = mask_.entries();
  return r;
}

std::size_t Engine::field_cell(Vec2 p) const {
  return std::size_t(sampler_.cell_row(p.y)) * std::size_t(shape_.cols) +
         std::size_t(sampler_.cell_col(p.x));
}

EngineStatus Engine::run(const MarkSink& sink) {
  sink_ = &sink;
  Vec2 p;
  const Known* data = nullptr;
  while (next_seed(p, data)) {
    const EngineStatus st = try_seed(p, data);
    if (st != EngineStatus::ok) return st;
  }
  return EngineStatus::ok;
}

}  // namespace engine

namespace {
std::size_t layout_size(const ShapeView& shape, const EngineOptions& options,
                        const engine::Plan& plan) {
  engine::Engine e(shape, options, plan);
  e.set_geometry();
  engine::Carver measure(nullptr, 0);
  e.carve(measure);
  return measure.overflowed() ? SIZE_MAX : measure.used();
}
}  // namespace

EngineSizes measured_sizes(const EngineRun& run) {
  auto room = [](std::size_t peak) { return peak + peak / 16 + 8; };
  EngineSizes s;
  s.points = room(run.peak_points);
  s.runs = room(run.peak_runs);
  s.neighbours = room(run.peak_neighbours);
  s.secondary = room(run.peak_secondary);
  s.line_below = room(run.peak_below);
  s.line_above = room(run.peak_above);
  s.barrier_entries = room(run.barrier_entries);
  s.field_entries = room(run.field_entries);
  s.mask_entries = room(run.mask_entries);
  return s;
}

std::size_t engine_bytes_needed(const ShapeView& shape, const EngineOptions& options) {
  engine::Plan plan;
  if (!engine::make_plan(shape, options, plan)) return 0;
  return layout_size(shape, options, plan);
}

EngineRun run_engine(const ShapeView& shape, const EngineOptions& options, void* arena,
                     std::size_t arena_bytes, const MarkSink& sink) {
  EngineRun result;
  engine::Plan plan;
  if (!engine::make_plan(shape, options, plan)) {
    result.status = EngineStatus::invalid_shape;
    return result;
  }
  engine::Engine e(shape, options, plan);
  e.set_geometry();
  engine::Carver carver(arena, arena_bytes);
  e.carve(carver);
  if (carver.overflowed() || arena == nullptr) {
    result.status = EngineStatus::arena_exhausted;
    return result;
  }
  if (!e.build()) {
    result.status = EngineStatus::arena_exhausted;
    return result;
  }
  const EngineStatus st = e.run(sink);
  result = e.stats();
  result.status = st;
  result.arena_used = carver.used();
  return result;
}

}  // namespace burin::core
