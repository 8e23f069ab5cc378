#include "mask_test.hpp"
#include "floor_int.hpp"

#include <cmath>

namespace burin::engine {

template <class F>
void MaskTest::for_each_edge(const ShapeView& shape, F&& f) {
  for (const std::span<const Vec2> curve : shape.mask) {
    if (curve.size() < 3) continue;
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const Vec2 a = curve[i], b = curve[(i + 1) % curve.size()];
      if (a == b || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) ||
          !std::isfinite(b.y))
        continue;
      f(a, b);
    }
  }
}

void MaskTest::set_geometry(double x0, double y0, double cell, int cols, int rows) {
  x0_ = x0;
  y0_ = y0;
  cell_ = cell;
  cols_ = cols;
  rows_ = rows;
  grid_.set_geometry(x0, y0, cell, cell, cols, rows);
}

std::size_t MaskTest::edge_count(const ShapeView& shape) {
  std::size_t n = 0;
  for_each_edge(shape, [&](Vec2, Vec2) { ++n; });
  return n;
}

std::size_t MaskTest::entries_bound(const ShapeView& shape) const {
  std::size_t n = 0;
  for_each_edge(shape, [&](Vec2 a, Vec2 b) { n += grid_.entries_bound(a, b); });
  return n;
}

void MaskTest::carve(Carver& carver, const ShapeView& shape, std::size_t entry_capacity) {
  edge_count_ = edge_count(shape);
  edges_ = carver.take<Segment>(edge_count_);
  grid_.carve(carver, edge_count_, entry_capacity);
  centre_inside_ = carver.take<std::uint8_t>(std::size_t(cols_) * std::size_t(rows_));
  flips_ = carver.take<std::uint8_t>(std::size_t(cols_) + 1);
}

void MaskTest::build(const ShapeView& shape) {
  std::size_t n = 0;
  for_each_edge(shape, [&](Vec2 a, Vec2 b) { edges_[n++] = {a, b}; });
  grid_.build(edges_, edge_count_);
  // Scanline through each row of cell centres: an edge crossing the row toggles every centre
  // to the right of the crossing.
  for (int r = 0; r < rows_; ++r) {
    const double y = y0_ + (r + 0.5) * cell_;
    for (int c = 0; c <= cols_; ++c) flips_[c] = 0;
    for (std::size_t e = 0; e < edge_count_; ++e) {
      const Vec2 a = edges_[e].a, b = edges_[e].b;
      if ((a.y > y) == (b.y > y)) continue;
      const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
      const double first = std::floor((x - x0_) / cell_ - 0.5) + 1;
      const int c = first < 0 ? 0 : first > cols_ ? cols_ : static_cast<int>(first);
      flips_[c] ^= 1;
    }
    std::uint8_t state = 0;
    for (int c = 0; c < cols_; ++c) {
      state ^= flips_[c];
      centre_inside_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)] = state;
    }
  }
}

bool MaskTest::inside(Vec2 p) const {
  if (edge_count_ == 0) return true;
  const int c = floor_int((p.x - x0_) / cell_), r = floor_int((p.y - y0_) / cell_);
  if (c < 0 || r < 0 || c >= cols_ || r >= rows_) return false;
  bool in = centre_inside_[std::size_t(r) * std::size_t(cols_) + std::size_t(c)] != 0;
  if (grid_.bin_empty(c, r)) return in;
  const Vec2 centre{x0_ + (c + 0.5) * cell_, y0_ + (r + 0.5) * cell_};
  grid_.for_bin(c, r, [&](std::uint32_t s) {
    if (crossing_param(centre, p, edges_[s].a, edges_[s].b, true) >= 0) in = !in;
    return false;
  });
  return in;
}

int MaskTest::crossings(Vec2 a, Vec2 b, double* ts) const {
  if (edge_count_ == 0) return 0;
  std::uint32_t ids[kMaxCrossings];
  int n = 0;
  bool overflow = false;
  grid_.traverse(a, b, [&](int c, int r) {
    grid_.for_bin(c, r, [&](std::uint32_t s) {
      const double t = crossing_param(a, b, edges_[s].a, edges_[s].b, false);
      if (t < 0) return false;
      for (int k = 0; k < n; ++k)
        if (ids[k] == s) return false;  // the same edge seen from another bin
      if (n >= kMaxCrossings) {
        overflow = true;
        return true;
      }
      int k = n++;  // insertion sort by t
      while (k > 0 && ts[k - 1] > t) {
        ts[k] = ts[k - 1];
        ids[k] = ids[k - 1];
        --k;
      }
      ts[k] = t;
      ids[k] = s;
      return false;
    });
    return overflow;
  });
  return overflow ? -1 : n;
}

}  // namespace burin::engine
