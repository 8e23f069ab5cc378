#include "occupancy.hpp"

#include <algorithm>
#include <cmath>

namespace burin::engine {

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
  cols_ = std::max(1, static_cast<int>(std::ceil(width / w_ - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / w_ - 1e-9)));
  max_ring_ = std::max(cols_, rows_);
}

void Occupancy::carve(Carver& carver, std::size_t point_capacity) {
  head_ = carver.take<std::int32_t>(std::size_t(cols_) * std::size_t(rows_));
  pool_ = carver.take<OccupancyPoint>(point_capacity);
  capacity_ = point_capacity;
}

void Occupancy::clear() {
  for (std::size_t i = 0, n = std::size_t(cols_) * std::size_t(rows_); i < n; ++i) head_[i] = -1;
  used_ = 0;
}

std::size_t Occupancy::cell_of(double x, double y) const {
  const int c = std::clamp(static_cast<int>(std::floor((x - x0_) / w_)), 0, cols_ - 1);
  const int r = std::clamp(static_cast<int>(std::floor((y - y0_) / w_)), 0, rows_ - 1);
  return std::size_t(r) * std::size_t(cols_) + std::size_t(c);
}

bool Occupancy::insert(Vec2 p, std::int32_t line, std::int32_t index) {
  if (used_ >= capacity_) return false;
  const std::size_t cell = cell_of(p.x, p.y);
  pool_[used_] = {p.x, p.y, head_[cell], line, index, 0};
  head_[cell] = static_cast<std::int32_t>(used_);
  ++used_;
  return true;
}

void Occupancy::roll_back_to(std::size_t size) {
  while (used_ > size) {
    --used_;
    const OccupancyPoint& q = pool_[used_];
    head_[cell_of(q.x, q.y)] = q.next;
  }
}

double Occupancy::distance(Vec2 p, double dmin, double dmax, std::int32_t self_line,
                           std::int32_t self_index, std::int32_t self_gap,
                           const SegmentGrid* barriers) const {
  const int pc = std::clamp(static_cast<int>(std::floor((p.x - x0_) / w_)), 0, cols_ - 1);
  const int pr = std::clamp(static_cast<int>(std::floor((p.y - y0_) / w_)), 0, rows_ - 1);
  // k x k rings with k = min(2 l_max + 1, 2 ceil(dmax / w) + 1).
  const int rings = std::min(max_ring_, static_cast<int>(std::ceil(dmax / w_)));
  const double dmin2 = dmin * dmin;
  double best2 = dmax * dmax;
  bool found = false;
  const bool check_barriers = barriers != nullptr && !barriers->empty();
  for (int ring = 0; ring <= rings; ++ring) {
    const int r0 = pr - ring, r1 = pr + ring, c0 = pc - ring, c1 = pc + ring;
    for (int r = std::max(r0, 0); r <= std::min(r1, rows_ - 1); ++r) {
      const bool edge_row = r == r0 || r == r1;
      const int cstep = edge_row ? 1 : std::max(1, c1 - c0);
      // Rows and columns of cells this far from p cannot hold anything nearer than best.
      const double ry = r < pr ? p.y - (y0_ + (r + 1) * w_) : r > pr ? (y0_ + r * w_) - p.y : 0;
      if (ry > 0 && ry * ry >= best2) continue;
      for (int c = c0; c <= c1; c += cstep) {
        if (c < 0 || c >= cols_) continue;
        const double rx = c < pc ? p.x - (x0_ + (c + 1) * w_) : c > pc ? (x0_ + c * w_) - p.x : 0;
        if (rx > 0 && rx * rx + (ry > 0 ? ry * ry : 0) >= best2) continue;
        for (std::int32_t i = head_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)]; i >= 0;
             i = pool_[i].next) {
          const OccupancyPoint& q = pool_[i];
          if (q.line == self_line && std::abs(q.index - self_index) < self_gap) continue;
          const double dx = q.x - p.x, dy = q.y - p.y;
          const double d2 = dx * dx + dy * dy;
          if (d2 >= best2) continue;
          if (check_barriers && barriers->blocked(p, {q.x, q.y})) continue;
          if (d2 <= dmin2) return dmin;
          best2 = d2;
          found = true;
        }
      }
    }
    // Points in the next ring are at least ring * w away.
    const double reach = ring * w_;
    if (best2 <= reach * reach) break;
  }
  return found ? std::sqrt(best2) : dmax;  // exactly dmax: sqrt(dmax^2) may round below
}

bool Occupancy::at_least(Vec2 p, double dmin, const SegmentGrid* barriers) const {
  return distance(p, (1 - kEpsilon) * dmin, dmin, -1, 0, 0, barriers) >= dmin;
}

}  // namespace burin::engine
