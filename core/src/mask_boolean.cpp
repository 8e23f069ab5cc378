// The only translation unit that includes CGAL (heavy templates). See mask_boolean.hpp.
#include "burin/core/mask_boolean.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace burin::core {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// Distinct consecutive points, without a repeated closing point.
Polygon to_polygon(const Polyline& curve) {
  Polygon poly;
  for (Vec2 p : curve) {
    const Kernel::Point_2 q(p.x, p.y);
    if (poly.is_empty() || *(poly.vertices_end() - 1) != q) poly.push_back(q);
  }
  while (poly.size() > 1 && *poly.vertices_begin() == *(poly.vertices_end() - 1))
    poly.erase(poly.vertices_end() - 1);
  return poly;
}

bool all_collinear(const Polygon& poly) {
  const auto first = poly.vertices_begin();
  for (auto v = first + 2; v != poly.vertices_end(); ++v)
    if (!CGAL::collinear(*first, *(first + 1), *v)) return false;
  return true;
}

std::string problem_of(const Polygon& poly) {
  if (poly.size() < 3) return "a closed curve needs at least 3 distinct points";
  if (!poly.is_simple()) return "the closed curve crosses or touches itself";
  if (poly.orientation() == CGAL::COLLINEAR) return "the closed curve encloses no area";
  return "";
}

Polygon checked(const Polyline& curve, const char* what) {
  Polygon poly = to_polygon(curve);
  const std::string problem = problem_of(poly);
  if (!problem.empty()) throw std::invalid_argument(std::string(what) + ": " + problem);
  if (poly.is_clockwise_oriented()) poly.reverse_orientation();
  return poly;
}

PolygonSet even_odd_region(const std::vector<Polyline>& mask) {
  PolygonSet set;
  for (std::size_t i = 0; i < mask.size(); ++i)
    set.symmetric_difference(checked(mask[i], ("mask curve " + std::to_string(i)).c_str()));
  return set;
}

Polyline to_polyline(const Polygon& poly) {
  Polyline out;
  out.reserve(poly.size());
  for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v)
    out.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  return out;
}

std::vector<Polyline> to_mask(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<Polyline> mask;
  for (const PolygonWithHoles& part : parts) {
    mask.push_back(to_polyline(part.outer_boundary()));
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) mask.push_back(to_polyline(*h));
  }
  return mask;
}

// The corners of a regular polygon around the circle of radius r (its edges touch the circle).
std::vector<Vec2> disc_around(double r) {
  constexpr int kSides = 64;
  const double corner = r / std::cos(std::numbers::pi / kSides);
  std::vector<Vec2> out;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kSides;
    out.push_back({corner * std::cos(a), corner * std::sin(a)});
  }
  return out;
}

// The region grown by r: itself plus, for every edge, the convex hull of the disc polygon
// around both ends (region + disc = region + boundary + disc). Only Booleans CGAL already
// instantiates here: with minkowski_sum_2 this one file compiled for over 17 minutes on the
// loaded build machine.
PolygonSet grown(const std::vector<Polyline>& mask, double r) {
  PolygonSet set = even_odd_region(mask);
  const std::vector<Vec2> disc = disc_around(r);
  std::vector<Polygon> capsules;
  for (const Polyline& curve : mask) {
    const Polygon poly = to_polygon(curve);
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e) {
      std::vector<Kernel::Point_2> corners, hull;
      for (const Kernel::Point_2& end : {e->source(), e->target()})
        for (Vec2 d : disc)
          corners.emplace_back(CGAL::to_double(end.x()) + d.x, CGAL::to_double(end.y()) + d.y);
      CGAL::convex_hull_2(corners.begin(), corners.end(), std::back_inserter(hull));
      // Far from the origin a tiny halo vanishes in rounding; a degenerate hull adds nothing.
      if (hull.size() >= 3) capsules.emplace_back(hull.begin(), hull.end());
    }
  }
  set.join(capsules.begin(), capsules.end());
  return set;
}

}  // namespace

// The painted region as one polygon set per painted shape, indexed by bounding box (an R-tree):
// a mask is cut by the union of only the pieces whose boxes meet its own. With everything in
// one polygon set, every cut paid for the whole page: occlusion of n shapes was quadratic.
namespace {
using IndexPoint = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
using IndexBox = boost::geometry::model::box<IndexPoint>;
}  // namespace

struct PaintedRegion::Impl {
  std::vector<PolygonSet> pieces;
  boost::geometry::index::rtree<std::pair<IndexBox, std::size_t>, boost::geometry::index::rstar<16>>
      index;
};

namespace {

IndexBox index_box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y1}};
}

// Bounding box of a polygon set, widened by a rounding margin: the exact coordinates are
// rounded to double here, and the box must contain the set.
IndexBox bbox_of(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  CGAL::Bbox_2 b = parts.front().outer_boundary().bbox();
  for (const PolygonWithHoles& part : parts) b += part.outer_boundary().bbox();
  const auto widen = [](double v, double dir) { return v + dir * 1e-9 * (1 + std::abs(v)); };
  return index_box(widen(b.xmin(), -1), widen(b.ymin(), -1), widen(b.xmax(), 1),
                   widen(b.ymax(), 1));
}

// Bounding box of mask curves (their points are exact: doubles converted without rounding).
IndexBox bbox_of(const std::vector<Polyline>& mask) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Polyline& curve : mask)
    for (Vec2 p : curve)
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
  return index_box(x0, y0, x1, y1);
}

}  // namespace

PaintedRegion::PaintedRegion() : impl_(std::make_unique<Impl>()) {}
PaintedRegion::~PaintedRegion() = default;

void PaintedRegion::paint(const std::vector<Polyline>& mask, double halo_mm) {
  PolygonSet piece = halo_mm > 0 ? grown(mask, halo_mm) : even_odd_region(mask);
  if (piece.is_empty()) return;
  impl_->index.insert({bbox_of(piece), impl_->pieces.size()});
  impl_->pieces.push_back(std::move(piece));
}

std::vector<Polyline> PaintedRegion::outline() const {
  PolygonSet painted;
  for (const PolygonSet& piece : impl_->pieces) painted.join(piece);
  return to_mask(painted);
}

bool PaintedRegion::empty() const {
  return impl_->pieces.empty();
}

std::vector<Polyline> PaintedRegion::visible_part(const std::vector<Polyline>& mask) const {
  std::vector<std::pair<IndexBox, std::size_t>> hits;
  impl_->index.query(boost::geometry::index::intersects(bbox_of(mask)), std::back_inserter(hits));
  if (hits.empty()) return mask;  // nothing painted near it
  // Painting order, so that the union (and the result) does not depend on the tree's layout.
  std::vector<std::size_t> order;
  for (const auto& h : hits) order.push_back(h.second);
  std::sort(order.begin(), order.end());
  PolygonSet joined;
  const PolygonSet* painted = &impl_->pieces[order.front()];
  if (order.size() > 1) {
    joined = *painted;
    for (std::size_t k = 1; k < order.size(); ++k) joined.join(impl_->pieces[order[k]]);
    painted = &joined;
  }
  PolygonSet set = even_odd_region(mask);
  // Untouched (or only touched along an edge): the curves stay exactly as given, in order.
  if (!set.do_intersect(*painted)) return mask;
  set.difference(*painted);
  return to_mask(set);
}

std::string closed_curve_problem(const Polyline& curve) {
  return problem_of(to_polygon(curve));
}

std::vector<Polyline> mask_union(const std::vector<Polyline>& mask, const Polyline& curve) {
  PolygonSet set = even_odd_region(mask);
  set.join(checked(curve, "curve"));
  return to_mask(set);
}

std::vector<Polyline> mask_difference(const std::vector<Polyline>& mask, const Polyline& curve) {
  PolygonSet set = even_odd_region(mask);
  set.difference(checked(curve, "curve"));
  return to_mask(set);
}

std::vector<Polyline> fill_region(const std::vector<Polyline>& subpaths, FillRule rule) {
  // Winding number by levels: level[w] is the region of winding w != 0 so far. Adding a simple
  // curve of orientation s moves the part of every level inside it from w to w + s (and the
  // still unpainted part inside it to s); only Booleans this file already uses.
  std::map<int, PolygonSet> level;
  PolygonSet even_odd;
  for (std::size_t i = 0; i < subpaths.size(); ++i) {
    Polygon poly = to_polygon(subpaths[i]);
    // Collinear first: CGAL's orientation() requires a simple polygon, and a subpath that only
    // goes back and forth along a line encloses nothing (it is no crossing to report).
    if (poly.size() < 3 || all_collinear(poly)) continue;
    if (!poly.is_simple())
      throw std::invalid_argument("subpath " + std::to_string(i + 1) + " crosses itself");
    const int s = poly.is_clockwise_oriented() ? -1 : 1;
    if (s < 0) poly.reverse_orientation();
    if (rule == FillRule::evenodd) {
      even_odd.symmetric_difference(poly);
      continue;
    }
    std::map<int, PolygonSet> next;
    PolygonSet unpainted_inside(poly);
    for (auto& [w, region] : level) {
      PolygonSet inside = region, outside = region;
      inside.intersection(poly);
      outside.difference(poly);
      unpainted_inside.difference(region);
      next[w].join(outside);
      next[w + s].join(inside);
    }
    next[s].join(unpainted_inside);
    next.erase(0);
    std::erase_if(next, [](const auto& entry) { return entry.second.is_empty(); });
    level = std::move(next);
  }
  if (rule == FillRule::evenodd) return to_mask(even_odd);
  PolygonSet painted;
  for (const auto& [w, region] : level) painted.join(region);
  return to_mask(painted);
}

std::vector<Polyline> mask_intersection(const std::vector<Polyline>& a,
                                        const std::vector<Polyline>& b) {
  PolygonSet set = even_odd_region(a);
  set.intersection(even_odd_region(b));
  return to_mask(set);
}

double mask_area(const std::vector<Polyline>& mask) {
  std::vector<PolygonWithHoles> parts;
  even_odd_region(mask).polygons_with_holes(std::back_inserter(parts));
  double area = 0;
  for (const PolygonWithHoles& part : parts) {
    area += CGAL::to_double(part.outer_boundary().area());
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h)
      area -= std::abs(CGAL::to_double(h->area()));
  }
  return area;
}

}  // namespace burin::core
