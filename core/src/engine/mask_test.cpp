#include "mask_test.hpp"

#include <algorithm>
#include <cmath>

#include "floor_int.hpp"

namespace burin::core::engine {

namespace {
// Where p->q touches a->b: the parameter t along p->q (clamped to [0, 1]), or -1. Parallel
// segments give -1: a stretch along a collinear edge is bounded by the touches of the edges
// next to it, and its state is decided at its midpoint like any other.
double touch_param(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 r = q - p, s = b - a;
  const double den = cross(r, s);
  if (den == 0) return -1;
  const Vec2 ap = a - p;
  const double t = cross(ap, s) / den;
  const double u = cross(ap, r) / den;
  constexpr double lo = -MaskTest::kTouchSlack, hi = 1 + MaskTest::kTouchSlack;
  if (!(t >= lo && t <= hi && u >= lo && u <= hi)) return -1;
  return std::clamp(t, 0.0, 1.0);
}
}  // namespace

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
  y0_ = y0;
  inv_cell_ = 1 / cell;
  rows_ = rows;
  grid_.set_geometry(x0, y0, cell, cell, cols, rows);
}

// Clamped, so every height maps to a band and the map is monotonic: an edge whose height range
// holds y is listed in y's band, also for heights off the grid.
int MaskTest::band_of(double y) const {
  return std::clamp(floor_int((y - y0_) * inv_cell_), 0, rows_ - 1);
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

std::size_t MaskTest::band_entries(const ShapeView& shape) const {
  std::size_t n = 0;
  for_each_edge(shape, [&](Vec2 a, Vec2 b) {
    n += std::size_t(band_of(std::max(a.y, b.y)) - band_of(std::min(a.y, b.y)) + 1);
  });
  return n;
}

void MaskTest::carve(Carver& carver, const ShapeView& shape, std::size_t entry_capacity) {
  edge_count_ = edge_count(shape);
  edges_ = carver.take<Segment>(edge_count_);
  grid_.carve(carver, entry_capacity, edge_count_);
  band_start_ = carver.take<std::uint32_t>(std::size_t(rows_) + 1);
  band_items_ = carver.take<std::uint32_t>(band_entries(shape));
}

bool MaskTest::build(const ShapeView& shape) {
  std::size_t n = 0;
  for_each_edge(shape, [&](Vec2 a, Vec2 b) { edges_[n++] = {a, b}; });
  if (!grid_.build(edges_, edge_count_)) return false;
  // Counting sort into bands: band_start_[r] first counts up to the end of band r, then
  // filling backwards brings it down to the band's start.
  for (int r = 0; r <= rows_; ++r) band_start_[r] = 0;
  for (std::size_t e = 0; e < edge_count_; ++e) {
    const int lo = band_of(std::min(edges_[e].a.y, edges_[e].b.y));
    const int hi = band_of(std::max(edges_[e].a.y, edges_[e].b.y));
    for (int r = lo; r <= hi; ++r) ++band_start_[r];
  }
  std::uint32_t sum = 0;
  for (int r = 0; r < rows_; ++r) band_start_[r] = sum += band_start_[r];
  band_start_[rows_] = sum;
  for (std::size_t e = edge_count_; e-- > 0;) {
    const int lo = band_of(std::min(edges_[e].a.y, edges_[e].b.y));
    const int hi = band_of(std::max(edges_[e].a.y, edges_[e].b.y));
    for (int r = lo; r <= hi; ++r) band_items_[--band_start_[r]] = static_cast<std::uint32_t>(e);
  }
  return true;
}

bool MaskTest::locate(Vec2 p, bool open) const {
  if (edge_count_ == 0) return true;
  const int r = band_of(p.y);
  bool in = false;
  for (std::uint32_t k = band_start_[r]; k < band_start_[r + 1]; ++k) {
    const Segment& e = edges_[band_items_[k]];
    if (open && cross(e.b - e.a, p - e.a) == 0 && std::min(e.a.x, e.b.x) <= p.x &&
        p.x <= std::max(e.a.x, e.b.x) && std::min(e.a.y, e.b.y) <= p.y &&
        p.y <= std::max(e.a.y, e.b.y))
      return false;
    if ((e.a.y > p.y) == (e.b.y > p.y)) continue;  // half-open: ends at p's height count once
    const Vec2 lo = e.a.y < e.b.y ? e.a : e.b, hi = e.a.y < e.b.y ? e.b : e.a;
    // The edge meets the ray to the right of p: p lies left of lo->hi (hi.y > lo.y).
    if ((lo.x - p.x) * (hi.y - lo.y) + (p.y - lo.y) * (hi.x - lo.x) > 0) in = !in;
  }
  return in;
}

int MaskTest::crossings(Vec2 a, Vec2 b, double* ts) const {
  if (edge_count_ == 0) return 0;
  std::uint32_t ids[kMaxCrossings];
  int n = 0;
  bool overflow = false;
  grid_.traverse(a, b, [&](int c, int r) {
    grid_.for_bin(c, r, [&](std::uint32_t s) {
      const double t = touch_param(a, b, edges_[s].a, edges_[s].b);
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

}  // namespace burin::core::engine
