// Even-odd inside tests and crossings against a shape's mask curves (nested, closed), for
// seeding, for stopping streamlines that leave the mask and for clipping marks geometrically.
//
// One definition of "inside" serves tracing and clipping: the crossing number of the ray from p
// towards +x with the half-open rule (an edge counts if exactly one of its ends lies above p's
// height). The rule needs no reference point whose own state could be degenerate: mask
// vertices on the bbox, on cell boundaries or on a streamline's path all get a consistent
// answer. The ray only meets edges whose height range holds p.y, listed per row band of the
// grid, so a query reads one band.
#pragma once
#include <cstdint>

#include "burin/core/shape_view.hpp"
#include "segment_grid.hpp"

namespace burin::core::engine {

class MaskTest {
 public:
  static constexpr int kMaxCrossings = 64;  // per segment; more ends the run with a status
  // Parameter slack of a touch (1e-9 of a 100 mm edge is 0.1 nm): far above rounding, far
  // below anything a pen can draw.
  static constexpr double kTouchSlack = 1e-9;

  void set_geometry(double x0, double y0, double cell, int cols, int rows);
  static std::size_t edge_count(const ShapeView& shape);
  // Segment-grid entries (for crossings); the row bands are sized by carve itself.
  std::size_t entries_bound(const ShapeView& shape) const;
  void carve(Carver& carver, const ShapeView& shape, std::size_t entry_capacity);
  bool build(const ShapeView& shape);  // false: fewer grid entries carved than the edges need
  std::size_t entries() const { return grid_.entries(); }

  bool has_mask() const { return edge_count_ > 0; }
  bool inside(Vec2 p) const { return locate(p, false); }
  // Inside and not on any edge: seeds start strictly inside, so a streamline never begins on
  // the boundary (a seed on a mask edge along the bbox would start a mark that the clip can
  // keep only as a line on the edge).
  bool strictly_inside(Vec2 p) const { return locate(p, true); }
  // Sorted parameters t in [0, 1] where a->b touches mask edges (closed, with a slack of
  // kTouchSlack in both segments' parameters so that an edge end on a->b, or a->b's end on an
  // edge, is never lost to rounding); count, or -1 if more than kMaxCrossings.
  int crossings(Vec2 a, Vec2 b, double* ts) const;

  // Walks a->b from `state` (1 inside, 0 outside, -1 unknown) and calls on_change(t, inside)
  // where the state changes. The state of each stretch between touches is inside() at its
  // midpoint, so touches that do not cross (a vertex grazed, a point on an edge) change
  // nothing. Returns the state just before b, or -2 on too many crossings.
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
  int band_of(double y) const;
  bool locate(Vec2 p, bool open) const;
  std::size_t band_entries(const ShapeView& shape) const;
  SegmentGrid grid_;
  Segment* edges_ = nullptr;
  std::uint32_t* band_start_ = nullptr;  // rows + 1 offsets into band_items_
  std::uint32_t* band_items_ = nullptr;  // edge ids whose height range meets the band
  std::size_t edge_count_ = 0;
  double y0_ = 0, inv_cell_ = 1;  // mm, 1/mm
  int rows_ = 0;
};

}  // namespace burin::core::engine
