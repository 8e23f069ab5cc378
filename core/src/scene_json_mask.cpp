// Mask curve validation: the engine's even-odd clipping is only meaningful for simple curves
// that do not touch each other, so every intersection is rejected before hatching. Segments go
// into a quadtree whose leaves hold few segments, so a mask with 10^5 points is checked in well
// under a second, and the pair tests are capped so no input makes it hang.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scene_json_detail.hpp"

namespace burin::core::scene_json {

namespace {

struct Segment {
  Vec2 a, b;
  std::uint32_t curve, index;  // curve number and index of its first point
};

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {  // p collinear with ab
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments touch or cross.
bool segments_meet(const Segment& s, const Segment& t) {
  const double d1 = orient(t.a, t.b, s.a), d2 = orient(t.a, t.b, s.b);
  const double d3 = orient(s.a, s.b, t.a), d4 = orient(s.a, s.b, t.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && on_segment(t.a, t.b, s.a)) || (d2 == 0 && on_segment(t.a, t.b, s.b)) ||
         (d3 == 0 && on_segment(s.a, s.b, t.a)) || (d4 == 0 && on_segment(s.a, s.b, t.b));
}

// Segments sharing a vertex of the same curve only conflict when they fold back onto each other.
bool adjacent(const Segment& s, const Segment& t, std::size_t curve_size) {
  if (s.curve != t.curve) return false;
  const std::size_t d = s.index > t.index ? s.index - t.index : t.index - s.index;
  return d == 1 || d == curve_size - 1;
}

bool folds_back(const Segment& s, const Segment& t) {
  // The shared vertex is s.b == t.a or t.b == s.a.
  const Vec2 shared = s.b == t.a ? s.b : s.a;
  const Vec2 p = s.b == t.a ? s.a : s.b, q = s.b == t.a ? t.b : t.a;
  return orient(shared, p, q) == 0 && dot(p - shared, q - shared) > 0;
}

std::vector<Vec2> dedupe(const Polyline& curve) {
  std::vector<Vec2> out;
  for (Vec2 p : curve)
    if (out.empty() || !(p == out.back())) out.push_back(p);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();  // explicit closing point
  return out;
}

double signed_area(const Polyline& c) {
  double a = 0;
  for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) a += cross(c[j], c[i]);
  return a / 2;
}

std::string where(Vec2 p) {
  return "(" + format_short(p.x) + ", " + format_short(p.y) + ")";
}

// Does segment s touch the closed box b (Liang-Barsky clipping, slightly padded)?
bool touches_box(const Segment& s, const BBox& b) {
  const double pad = 1e-9 * std::max(1.0, std::max(b.width(), b.height()));
  const Vec2 d = s.b - s.a;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {s.a.x - (b.x0 - pad), (b.x1 + pad) - s.a.x, s.a.y - (b.y0 - pad),
                       (b.y1 + pad) - s.a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

// Where two meeting segments meet: their crossing, else (touching, overlapping) the first end
// of one that lies on the other.
Vec2 meeting_point(const Segment& s, const Segment& t) {
  const Vec2 r = s.b - s.a, q = t.b - t.a;
  const double denom = cross(r, q);
  if (denom != 0) {
    const double u = std::clamp(cross(t.a - s.a, q) / denom, 0.0, 1.0);
    return s.a + r * u;
  }
  for (Vec2 p : {t.a, t.b})
    if (orient(s.a, s.b, p) == 0 && on_segment(s.a, s.b, p)) return p;
  return s.b == t.a || s.b == t.b ? s.b : s.a;
}

void report(const Segment& s, const Segment& t, const At& at) {
  const Segment& hi = s.curve >= t.curve ? s : t;
  const Segment& lo = s.curve >= t.curve ? t : s;
  const std::string near = where(meeting_point(s, t));
  if (s.curve == t.curve)
    (at / s.curve)
        .fail("mask curve crosses itself at " + near + " (its edges from points " +
              std::to_string(std::min(s.index, t.index)) + " and " +
              std::to_string(std::max(s.index, t.index)) + ")");
  (at / hi.curve)
      .fail("mask curve crosses or touches mask curve " + std::to_string(lo.curve) + " at " + near +
            " (edges from points " + std::to_string(hi.index) + " and " + std::to_string(lo.index) +
            "); masks must not meet");
}

// The farthest any point lies from the line through the curve's first point and the point
// farthest from it (city-block): 0 for points on one line.
double off_line(const Polyline& c) {
  const std::size_t a = 0;
  std::size_t b = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (std::fabs(c[i].x - c[0].x) + std::fabs(c[i].y - c[0].y) >
        std::fabs(c[b].x - c[0].x) + std::fabs(c[b].y - c[0].y))
      b = i;
  }
  const Vec2 d = c[b] - c[a];
  const double len = std::sqrt(dot(d, d));
  if (len == 0) return 0;
  double most = 0;
  for (Vec2 p : c) most = std::max(most, std::fabs(cross(d, p - c[a])) / len);
  return most;
}

void check_node(const std::vector<Segment>& segments, const std::vector<Polyline>& mask,
                const BBox& b, const std::vector<std::uint32_t>& ids, int depth, const At& at,
                std::size_t& budget) {
  constexpr std::size_t kLeafSize = 32;
  constexpr int kMaxDepth = 24;
  if (ids.size() <= kLeafSize || depth >= kMaxDepth) {
    const std::size_t pairs = ids.size() * (ids.size() - std::min<std::size_t>(ids.size(), 1)) / 2;
    if (pairs > budget)
      at.fail("mask curves too dense to check for intersections (over " +
              std::to_string(ids.size()) + " edges within " + format_short(b.width()) + " x " +
              format_short(b.height()) + " mm); simplify them");
    budget -= pairs;
    for (std::size_t p = 0; p < ids.size(); ++p)
      for (std::size_t q = p + 1; q < ids.size(); ++q) {
        const Segment& s = segments[ids[p]];
        const Segment& t = segments[ids[q]];
        const bool adj = adjacent(s, t, mask[s.curve].size());
        if (adj ? folds_back(s, t) : segments_meet(s, t)) report(s, t, at);
      }
    return;
  }
  const double mx = (b.x0 + b.x1) / 2, my = (b.y0 + b.y1) / 2;
  const BBox quads[4] = {
      {b.x0, b.y0, mx, my}, {mx, b.y0, b.x1, my}, {b.x0, my, mx, b.y1}, {mx, my, b.x1, b.y1}};
  std::vector<std::uint32_t> inside[4];
  for (std::uint32_t id : ids) {
    const Segment& s = segments[id];
    // Most segments lie within one quadrant: decide by their bbox; clip only the straddlers.
    const bool left = std::max(s.a.x, s.b.x)<mx, right = std::min(s.a.x, s.b.x)> mx;
    const bool top = std::max(s.a.y, s.b.y)<my, bottom = std::min(s.a.y, s.b.y)> my;
    if ((left || right) && (top || bottom)) {
      inside[(right ? 1 : 0) + (bottom ? 2 : 0)].push_back(id);
      continue;
    }
    for (int q = 0; q < 4; ++q)
      if (touches_box(s, quads[q])) inside[q].push_back(id);
  }
  for (int q = 0; q < 4; ++q)
    check_node(segments, mask, quads[q], inside[q], depth + 1, at, budget);
}

}  // namespace

void validate_mask(std::vector<Polyline>& mask, const At& at) {
  BBox box{1e300, 1e300, -1e300, -1e300};
  std::vector<Segment> segments;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = dedupe(mask[i]);
    const Polyline& c = mask[i];
    if (c.size() < 3)
      (at / i).fail("a mask curve needs at least 3 distinct points, got " +
                    std::to_string(c.size()));
    double extent = 0;
    for (Vec2 p : c) {
      box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x),
             std::max(box.y1, p.y)};
      extent = std::max({extent, std::fabs(p.x - c[0].x), std::fabs(p.y - c[0].y)});
    }
    constexpr double kFar = 1e7;  // mm: 10 km, far beyond any sheet; larger is a unit mix-up
    for (std::size_t k = 0; k < c.size(); ++k)
      if (!(std::fabs(c[k].x) <= kFar && std::fabs(c[k].y) <= kFar))
        (at / i).fail("point " + std::to_string(k) + " of the mask curve lies at " + where(c[k]) +
                      ", beyond 10 km from the origin (a unit mix-up?)");
    // Zero area with points off one line is a figure eight (a bow tie): the crossing check
    // below names where it crosses.
    if (std::fabs(signed_area(c)) <= 1e-9 * std::max(1.0, extent * extent) &&
        off_line(c) <= 1e-9 * std::max(1.0, extent))
      (at / i).fail("mask curve has zero area: its points lie on one line");
    for (std::size_t k = 0; k < c.size(); ++k)
      segments.push_back({c[k], c[(k + 1) % c.size()], std::uint32_t(i), std::uint32_t(k)});
  }
  if (segments.empty()) return;

  // Quadtree: split a box while it holds many segments, so dense clusters inside a large mask
  // (or adversarial inputs) never degrade to comparing every pair.
  std::vector<std::uint32_t> all(segments.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
  const BBox root{box.x0, box.y0, std::max(box.x1, box.x0 + 1e-9), std::max(box.y1, box.y0 + 1e-9)};
  std::size_t budget = 200'000'000;  // pair tests: about a second
  check_node(segments, mask, root, all, 0, at, budget);
}

}  // namespace burin::core::scene_json
