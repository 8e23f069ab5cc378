#include "exact_mask.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>

namespace burin::test {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

CGAL::Orientation orient(Vec2 a, Vec2 b, Vec2 c) {
  return CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y));
}
// p collinear with a-b: is it within the segment's box (then on the segment)?
bool within(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
}  // namespace

Side exact_side(const std::vector<Polyline>& mask, Vec2 p) {
  bool in = false;
  for (const Polyline& c : mask)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
      const Vec2 a = c[j], b = c[i];
      const CGAL::Orientation o = orient(a, b, p);
      if (o == CGAL::COLLINEAR && within(a, b, p)) return Side::boundary;
      // Crossing number along +x; comparisons of doubles are exact, and with lo below hi the
      // ray meets the edge right of p exactly when p is strictly left of lo->hi.
      if ((a.y > p.y) == (b.y > p.y)) continue;
      const bool up = b.y > a.y;  // a is lo
      const CGAL::Orientation left = up ? o : CGAL::opposite(o);
      if (left == CGAL::LEFT_TURN) in = !in;
    }
  return in ? Side::inside : Side::outside;
}

bool exact_segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const CGAL::Orientation o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
                          o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == CGAL::COLLINEAR && within(a, b, c)) || (o2 == CGAL::COLLINEAR && within(a, b, d)) ||
         (o3 == CGAL::COLLINEAR && within(c, d, a)) || (o4 == CGAL::COLLINEAR && within(c, d, b));
}

}  // namespace burin::test
