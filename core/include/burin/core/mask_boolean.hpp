// Mask editing (paper 4.2): Boolean set operations on a shape's even-odd mask region, with
// CGAL (exact predicates and constructions) kept in core/src/mask_boolean.cpp alone.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::core {

// Why `curve` cannot be a closed mask curve ("" when it can): fewer than 3 distinct points,
// zero area, or crossing itself. The closing edge is implicit; a repeated first point is fine.
std::string closed_curve_problem(const Polyline& curve);

// The even-odd region of `mask` (nested curves are holes) united with / minus the region
// inside `curve`, as non-crossing closed curves whose even-odd region is the result (each
// outer boundary followed by its holes).
// Precondition: closed_curve_problem() is "" for `curve` and every mask curve; otherwise
// throws std::invalid_argument naming the curve.
std::vector<Polyline> mask_union(const std::vector<Polyline>& mask, const Polyline& curve);
std::vector<Polyline> mask_difference(const std::vector<Polyline>& mask, const Polyline& curve);

// SVG fill rules (SVG 1.1 11.3): which points the closed subpaths of one filled path cover.
enum class FillRule { nonzero, evenodd };

// The region an SVG fill paints: the subpaths (each closed by its implicit edge, in their drawn
// orientation) under `rule`, as mask curves (outer boundaries and their holes, as mask_union()
// returns them). Subpaths may cross each other and nest; degenerate ones (fewer than 3 distinct
// points, no area) paint nothing and are dropped. A subpath that crosses itself throws
// std::invalid_argument naming its index ("subpath 3 crosses itself").
std::vector<Polyline> fill_region(const std::vector<Polyline>& subpaths, FillRule rule);
// The even-odd region of `a` intersected with that of `b` (a clip path applied to a fill).
std::vector<Polyline> mask_intersection(const std::vector<Polyline>& a,
                                        const std::vector<Polyline>& b);

// Paint order (occlusion, docs/scene-format.md): the union of the regions painted so far, from
// the top of the page down. Each region may be grown by a halo so that the marks below keep that
// much paper between themselves and its outline.
class PaintedRegion {
 public:
  PaintedRegion();
  ~PaintedRegion();
  PaintedRegion(const PaintedRegion&) = delete;
  PaintedRegion& operator=(const PaintedRegion&) = delete;

  // Adds the even-odd region of `mask` grown by `halo_mm` (>= 0) in every direction; a hole of
  // the mask shrinks by the same amount. The disc of the halo is a 64-gon around the circle,
  // so every point within halo_mm of the outline is covered (at most 0.12 % more).
  void paint(const std::vector<Polyline>& mask, double halo_mm);
  bool empty() const;
  // Everything painted so far as mask curves (outer boundaries and holes, even-odd).
  std::vector<Polyline> outline() const;
  // The even-odd region of `mask` minus everything painted, as mask_difference() returns it;
  // empty when the region is covered completely; `mask` itself, unchanged, when no painted
  // region overlaps it (touching along an edge or at a point is no overlap).
  std::vector<Polyline> visible_part(const std::vector<Polyline>& mask) const;

 private:
  struct Impl;  // CGAL's polygon set, kept out of this header
  std::unique_ptr<Impl> impl_;
};

// Area (mm^2) of the even-odd region of non-crossing closed curves.
double mask_area(const std::vector<Polyline>& mask);

}  // namespace burin::core
