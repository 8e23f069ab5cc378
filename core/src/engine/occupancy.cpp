#include "occupancy.hpp"

#include <algorithm>
#include <cmath>

#include "floor_int.hpp"

namespace burin::core::engine {

namespace {
// Long runs mean fewer list steps; a cap keeps the whole-run test for our own streamline
// (positions within self_gap) effective where a streamline lingers in one cell.
constexpr std::uint32_t kMaxRunPoints = 32;
}  // namespace

double Occupancy::cell_size(double width, double height, double min_spacing) {
  double w = min_spacing;
  if (std::min(width, height) / w < 15) w = std::min(width, height) / 15;
  if (std::max(width, height) / w > 500) w = std::max(width, height) / 500;
  return w;
}

void Occupancy::set_geometry(double x0, double y0, double width, double height,
                             double min_spacing) {
  x0_ = x0;
  y0_ = y0;
  w_ = cell_size(width, height, min_spacing);
  inv_w_ = 1 / w_;
  cols_ = std::max(1, static_cast<int>(std::ceil(width / w_ - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / w_ - 1e-9)));
  max_ring_ = std::max(cols_, rows_);
}

void Occupancy::carve(Carver& carver, std::size_t point_capacity, std::size_t run_capacity) {
  head_ = carver.take<std::int32_t>(std::size_t(cols_) * std::size_t(rows_));
  capacity_ = std::min(point_capacity, kMaxPoints);
  run_capacity_ = std::min(run_capacity, capacity_);
  points_ = carver.take<Vec2>(capacity_);
  runs_ = carver.take<OccupancyRun>(run_capacity_);
}

void Occupancy::clear() {
  for (std::size_t i = 0, n = std::size_t(cols_) * std::size_t(rows_); i < n; ++i) head_[i] = -1;
  used_ = runs_used_ = peak_points_ = peak_runs_ = 0;
  peak_line_ = 0;
  has_line_ = false;
}

int Occupancy::column_of(double x) const {
  return cell_index((x - x0_) * inv_w_, cols_);
}
int Occupancy::row_of(double y) const {
  return cell_index((y - y0_) * inv_w_, rows_);
}
std::size_t Occupancy::cell_of(double x, double y) const {
  return std::size_t(row_of(y)) * std::size_t(cols_) + std::size_t(column_of(x));
}

bool Occupancy::insert(Vec2 p, std::int32_t line, std::int32_t index) {
  if (used_ >= capacity_) return false;
  const bool new_line = !has_line_ || line != line_;
  if (new_line ? index != 0 : index != (index > 0 ? forward_ + 1 : -(backward_ + 1))) return false;
  if (new_line) {
    has_line_ = true;
    line_ = line;
    line_first_ = used_;
    forward_ = backward_ = 0;
  } else if (index > 0) {
    if (backward_ > 0) return false;  // forward points all come before the backward ones
    peak_line_ = std::max(peak_line_, ++forward_);
  } else {
    peak_line_ = std::max(peak_line_, ++backward_);
  }
  const std::size_t cell = cell_of(p.x, p.y);
  const auto slot = static_cast<std::uint32_t>(used_);
  const std::int32_t h = head_[cell];
  // The newest point of the pool continues the cell's newest run if that run is this line's,
  // ends at the slot before, has room, and the step is not the turn from forward to backward.
  const bool turn = index == -1 && forward_ > 0;
  if (!new_line && !turn && h >= 0) {
    OccupancyRun& r = runs_[h];
    const std::uint32_t first = r.first_count >> 5, count = (r.first_count & 31) + 1;
    if (first >= line_first_ && first + count == slot && count < kMaxRunPoints) {
      ++r.first_count;
      points_[used_++] = p;
      peak_points_ = std::max(peak_points_, used_);
      return true;
    }
  }
  if (runs_used_ >= run_capacity_) return false;
  const auto run = static_cast<std::int32_t>(runs_used_++);
  peak_runs_ = std::max(peak_runs_, runs_used_);
  runs_[run] = {slot << 5, h};
  head_[cell] = run;
  points_[used_++] = p;
  peak_points_ = std::max(peak_points_, used_);
  return true;
}

void Occupancy::roll_back_to(std::size_t size) {
  // The newest point is the last of its cell's head run, and a run emptied this way is the
  // newest run: both pools shrink like stacks.
  while (used_ > size) {
    --used_;
    const std::size_t cell = cell_of(points_[used_].x, points_[used_].y);
    OccupancyRun& r = runs_[head_[cell]];
    if ((r.first_count & 31) == 0) {
      head_[cell] = r.next;
      --runs_used_;
    } else {
      --r.first_count;
    }
  }
  // What is left of the newest line (if anything): seed, then forward, then backward points.
  if (has_line_ && used_ <= line_first_) {
    has_line_ = false;
  } else if (has_line_) {
    const auto keep = static_cast<std::int32_t>(used_ - line_first_) - 1;
    forward_ = std::min(forward_, keep);
    backward_ = keep - forward_;
  }
}

double Occupancy::distance(Vec2 p, double dmin, double dmax, std::int32_t self_line,
                           std::int32_t self_index, std::int32_t self_gap,
                           const SegmentGrid* barriers, Vec2* witness) const {
  const int pc = column_of(p.x), pr = row_of(p.y);
  // k x k cells around p with k = min(2 l_max + 1, 2 ceil(dmax / w) + 1).
  // Compared as a double: a huge dmax (a spacing field of 1e9 mm) must not overflow the cast.
  const double wanted_rings = std::ceil(dmax * inv_w_);
  const int rings = wanted_rings < max_ring_ ? static_cast<int>(wanted_rings) : max_ring_;
  const double dmin2 = dmin * dmin;
  double best2 = dmax * dmax;
  std::int32_t best = -1;
  const bool check_barriers = barriers != nullptr && !barriers->empty();
  // Runs of the line in progress start at line_first_ or later (older lines lie below it).
  const std::size_t self_from =
      has_line_ && self_line >= 0 && self_line == line_ ? line_first_ : SIZE_MAX;
  // Scans one cell; true when a point within dmin ends the search.
  auto scan = [&](int c, int r) {
    for (std::int32_t k = head_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)]; k >= 0;
         k = runs_[k].next) {
      const OccupancyRun& run = runs_[k];
      const auto first = static_cast<std::int32_t>(run.first_count >> 5);
      const std::int32_t end = first + static_cast<std::int32_t>(run.first_count & 31) + 1;
      const bool self = std::size_t(first) >= self_from;
      if (self) {
        const std::int32_t a = index_of(std::size_t(first)), b = index_of(std::size_t(end - 1));
        const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
        if (hi - self_index < self_gap && self_index - lo < self_gap)
          continue;  // all of it too close along our own streamline
      }
      if (!self && !check_barriers) {
        // Every point counts: a branch-free minimum (conditional moves, no mispredictions).
        double m = best2;
        std::int32_t mi = -1;
        for (std::int32_t i = first; i < end; ++i) {
          const double dx = points_[i].x - p.x, dy = points_[i].y - p.y;
          const double d2 = dx * dx + dy * dy;
          const bool nearer = d2 < m;
          m = nearer ? d2 : m;
          mi = nearer ? i : mi;
        }
        if (mi < 0) continue;
        if (m <= dmin2) {
          if (witness != nullptr) *witness = points_[mi];
          return true;
        }
        best2 = m;
        best = mi;
        continue;
      }
      for (std::int32_t i = first; i < end; ++i) {
        const double dx = points_[i].x - p.x, dy = points_[i].y - p.y;
        const double d2 = dx * dx + dy * dy;
        if (d2 >= best2) continue;
        if (self && std::abs(index_of(std::size_t(i)) - self_index) < self_gap) continue;
        if (check_barriers && barriers->blocked(p, points_[i])) continue;
        if (d2 <= dmin2) {
          if (witness != nullptr) *witness = points_[i];
          return true;
        }
        best2 = d2;
        best = i;
      }
    }
    return false;
  };
  // p's own cell first: at_least's early answer is most often there.
  if (scan(pc, pr)) return dmin;
  const int c_lo = std::max(pc - rings, 0), c_hi = std::min(pc + rings, cols_ - 1);
  const int r_lo = std::max(pr - rings, 0), r_hi = std::min(pr + rings, rows_ - 1);
  // Distance from p to the cell's span along one axis (0 for p's own column or row).
  auto gap = [this](double v, double origin, int i, int own) {
    return i < own ? v - (origin + (i + 1) * w_) : i > own ? (origin + i * w_) - v : 0.0;
  };
  for (int r = r_lo; r <= r_hi; ++r) {
    const double ry = gap(p.y, y0_, r, pr), ry2 = ry * ry;
    if (ry2 >= best2) continue;
    // Outward from p's column: once a cell is beyond best, so is every cell past it.
    if (r != pr && scan(pc, r)) return dmin;
    for (int c = pc - 1; c >= c_lo; --c) {
      const double rx = gap(p.x, x0_, c, pc);
      if (rx * rx + ry2 >= best2) break;
      if (scan(c, r)) return dmin;
    }
    for (int c = pc + 1; c <= c_hi; ++c) {
      const double rx = gap(p.x, x0_, c, pc);
      if (rx * rx + ry2 >= best2) break;
      if (scan(c, r)) return dmin;
    }
  }
  if (best < 0) return dmax;  // exactly dmax: sqrt(dmax^2) may round below
  if (witness != nullptr) *witness = points_[best];
  return std::sqrt(best2);
}

bool Occupancy::at_least(Vec2 p, double dmin, const SegmentGrid* barriers, Vec2* witness) const {
  return distance(p, at_least_radius(dmin), dmin, -1, 0, 0, barriers, witness) >= dmin;
}

}  // namespace burin::core::engine
