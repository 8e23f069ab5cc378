// Mask editing (paper 4.2): Boolean set operations on a shape's even-odd mask region, with
// CGAL (exact predicates and constructions) kept in core/src/mask_boolean.cpp alone.
#pragma once
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin {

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

// Area (mm^2) of the even-odd region of non-crossing closed curves.
double mask_area(const std::vector<Polyline>& mask);

}  // namespace burin
