// Even-odd inside tests and crossings against a shape's mask curves (nested, closed), for
// seeding, for stopping streamlines that leave the mask and for clipping marks geometrically.
// Every cell centre's state is found once by a scanline; a point then only counts the mask
// edges between it and its cell centre, which lie in the cell's (dilated) bin.
#pragma once
#include <cstdint>

#include "burin/core/shape_view.hpp"
#include "segment_grid.hpp"

namespace burin::engine {

class MaskTest {
 public:
  static constexpr int kMaxCrossings = 64;  // per segment; more ends the run with a status

  void set_geometry(double x0, double y0, double cell, int cols, int rows);
  static std::size_t edge_count(const ShapeView& shape);
  std::size_t entries_bound(const ShapeView& shape) const;
  void carve(Carver& carver, const ShapeView& shape, std::size_t entry_capacity);
  void build(const ShapeView& shape);

  bool has_mask() const { return edge_count_ > 0; }
  bool inside(Vec2 p) const;
  // Sorted parameters t in [0, 1] where a->b touches mask edges; count, or -1 if more than
  // kMaxCrossings (pathological masks).
  int crossings(Vec2 a, Vec2 b, double* ts) const;

  // Walks a->b from `state` (1 inside, 0 outside, -1 unknown) and calls on_change(t, inside)
  // where the state changes. The state of each stretch between touches is decided at its
  // midpoint, so points lying exactly on an edge (a mask edge on the bbox) cannot flip the
  // parity the wrong way. Returns the state just before b, or -2 on too many crossings.
  template <class F>
  int walk(Vec2 a, Vec2 b, int state, F&& on_change) const {
    if (edge_count_ == 0) {
      if (state != 1) on_change(0.0, true);
      return 1;
    }
    double ts[kMaxCrossings];
    const int n = crossings(a, b, ts);
    if (n < 0) return -2;
    double prev = 0;
    for (int k = 0; k <= n; ++k) {
      const double next = k < n ? ts[k] : 1.0;
      if (next - prev <= 1e-12) continue;
      const bool s =
          (state >= 0 && n == 0) ? state == 1 : inside(a + (b - a) * (0.5 * (prev + next)));
      if (state != (s ? 1 : 0)) {
        on_change(prev, s);
        state = s ? 1 : 0;
      }
      prev = next;
    }
    return state;
  }

 private:
  template <class F>
  static void for_each_edge(const ShapeView& shape, F&& f);
  SegmentGrid grid_;
  Segment* edges_ = nullptr;
  std::uint8_t* centre_inside_ = nullptr;  // per cell: is its centre inside the mask
  std::uint8_t* flips_ = nullptr;          // scanline scratch, cols + 1
  std::size_t edge_count_ = 0;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int cols_ = 0, rows_ = 0;
};

}  // namespace burin::engine
