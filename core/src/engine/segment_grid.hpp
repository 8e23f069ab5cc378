// A uniform grid of bins holding line segments (the paper's collider grid, 6.1): segments are
// rasterized with the thin floating-point DDA (6.4) and dilated 3x3, so a query that visits
// every cell its own segment touches (supercover traversal) sees every segment it can cross.
// Used for barrier curves (at field resolution) and for mask edges (at occupancy resolution).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "arena.hpp"
#include "burin/base/vec2.hpp"
#include "floor_int.hpp"

namespace burin::core::engine {

struct Segment {
  Vec2 a, b;
};

// Where p->q meets a->b: the parameter t along p->q, or -1. Endpoint rules: closed on both
// (barriers: err on the side of a hit), or for parity counting t in (0, 1] and u in [0, 1) so
// that a crossing at a shared vertex counts once.
inline double crossing_param(Vec2 p, Vec2 q, Vec2 a, Vec2 b, bool parity_rules) {
  const Vec2 r = q - p, s = b - a;
  const double den = cross(r, s);
  if (den == 0) return -1;  // parallel: a measure-zero case for both uses
  const Vec2 ap = a - p;
  const double t = cross(ap, s) / den;
  const double u = cross(ap, r) / den;
  if (parity_rules) {
    if (t <= 0 || t > 1 || u < 0 || u >= 1) return -1;
  } else if (t < 0 || t > 1 || u < 0 || u > 1) {
    return -1;
  }
  return t;
}

class SegmentGrid {
 public:
  // Grid geometry: cols x rows cells of size cw x ch from (x0, y0).
  void set_geometry(double x0, double y0, double cw, double ch, int cols, int rows);
  // Bin entries segment a-b can add at most (9 per DDA cell), computed without memory.
  std::size_t entries_bound(Vec2 a, Vec2 b) const;
  // Carves start offsets and entries for up to `segment_capacity` segments; then build() fills
  // them. False (the grid left empty) when the segments need more entries than were carved: a
  // capacity below entries_bound() that a measured size gave. Offsets and segment ids take 16
  // bits when every value they can hold fits (docs/firmware.md, "RAM budget"), else 32.
  void carve(Carver& carver, std::size_t entry_capacity, std::size_t segment_capacity);
  bool build(const Segment* segments, std::size_t count);
  std::size_t entries() const { return entries_; }  // filled by build()

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double cw() const { return cw_; }
  double ch() const { return ch_; }
  bool empty() const { return count_ == 0; }
  bool bin_empty(int c, int r) const {
    const std::size_t i = std::size_t(r) * std::size_t(cols_) + std::size_t(c);
    return start_at(i) == start_at(i + 1);
  }
  const Segment& segment(std::uint32_t i) const { return segments_[i]; }
  // Visits the segment ids of bin (c, r).
  template <class F>
  bool for_bin(int c, int r, F&& f) const {
    const std::size_t i = std::size_t(r) * std::size_t(cols_) + std::size_t(c);
    for (std::uint32_t k = start_at(i), end = start_at(i + 1); k < end; ++k)
      if (f(item_at(k))) return true;
    return false;
  }

  // Supercover traversal (Amanatides-Woo) of p->q; f(c, r) returns true to stop early.
  // Returns true if f stopped it.
  template <class F>
  bool traverse(Vec2 p, Vec2 q, F&& f) const {
    const double ax = (p.x - x0_) / cw_, ay = (p.y - y0_) / ch_;
    const double bx = (q.x - x0_) / cw_, by = (q.y - y0_) / ch_;
    int ix = floor_int(ax), iy = floor_int(ay);
    const int ex = floor_int(bx), ey = floor_int(by);
    if (ix == ex && iy == ey)  // most steps stay inside one cell
      return ix >= 0 && iy >= 0 && ix < cols_ && iy < rows_ && !bin_empty(ix, iy) && f(ix, iy);
    const double dx = bx - ax, dy = by - ay;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const double inf = 1e300;
    const double tdx = dx != 0 ? 1.0 / std::fabs(dx) : inf;
    const double tdy = dy != 0 ? 1.0 / std::fabs(dy) : inf;
    double tmx = dx != 0 ? (sx > 0 ? (ix + 1 - ax) : (ax - ix)) * tdx : inf;
    double tmy = dy != 0 ? (sy > 0 ? (iy + 1 - ay) : (ay - iy)) * tdy : inf;
    const int n = std::abs(ex - ix) + std::abs(ey - iy);
    for (int k = 0; k <= n; ++k) {
      if (ix >= 0 && iy >= 0 && ix < cols_ && iy < rows_ && !bin_empty(ix, iy) && f(ix, iy))
        return true;
      if (tmx < tmy) {
        ix += sx;
        tmx += tdx;
      } else {
        iy += sy;
        tmy += tdy;
      }
    }
    return false;
  }

  // True if p->q touches any stored segment (closed endpoint rules).
  bool blocked(Vec2 p, Vec2 q) const;
  // Smallest t in [0, 1] where p->q meets a stored segment, or -1.
  double first_hit(Vec2 p, Vec2 q) const {
    std::uint32_t ignored;
    return first_hit_where(p, q, ignored, [](std::uint32_t) { return true; });
  }
  // The same over the segments `use(id)` accepts; `hit` is set to the segment met first.
  template <class Use>
  double first_hit_where(Vec2 p, Vec2 q, std::uint32_t& hit, Use&& use) const {
    double best = -1;
    if (count_ == 0) return best;
    traverse(p, q, [&](int c, int r) {
      for_bin(c, r, [&](std::uint32_t s) {
        if (!use(s)) return false;
        const double t = crossing_param(p, q, segments_[s].a, segments_[s].b, false);
        if (t >= 0 && (best < 0 || t < best)) {
          best = t;
          hit = s;
        }
        return false;
      });
      return false;
    });
    return best;
  }

 private:
  double x0_ = 0, y0_ = 0, cw_ = 1, ch_ = 1;
  int cols_ = 0, rows_ = 0;
  const Segment* segments_ = nullptr;
  std::size_t count_ = 0;
  template <class Index>
  bool fill(Index* start, Index* items, const Segment* segments, std::size_t count);
  std::uint32_t start_at(std::size_t i) const { return narrow_ ? start16_[i] : start32_[i]; }
  std::uint32_t item_at(std::size_t k) const { return narrow_ ? items16_[k] : items32_[k]; }

  // cols*rows + 1 offsets into the items, and the items: 16-bit when narrow_, else 32-bit.
  bool narrow_ = false;
  std::uint16_t *start16_ = nullptr, *items16_ = nullptr;
  std::uint32_t *start32_ = nullptr, *items32_ = nullptr;
  std::size_t entry_capacity_ = 0, entries_ = 0;
};

}  // namespace burin::core::engine
