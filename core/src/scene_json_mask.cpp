// Mask curve validation: the engine's even-odd clipping is only meaningful for simple curves
// that do not touch each other, so every intersection is rejected before hatching. Segments are
// bucketed into a uniform grid so a mask with 10^5 points is checked in well under a second.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scene_json_detail.hpp"

namespace burin::scene_json {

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
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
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
    if (std::fabs(signed_area(c)) <= 1e-9 * std::max(1.0, extent * extent))
      (at / i).fail("mask curve has zero area (its points are collinear)");
    for (std::size_t k = 0; k < c.size(); ++k)
      segments.push_back({c[k], c[(k + 1) % c.size()], std::uint32_t(i), std::uint32_t(k)});
  }
  if (segments.empty()) return;

  // Uniform grid of about one segment per cell; CSR buckets (counts, then fill).
  const int n = std::clamp(int(std::sqrt(double(segments.size()))), 1, 1024);
  const double cw = std::max(box.width(), 1e-9) / n, ch = std::max(box.height(), 1e-9) / n;
  auto cell = [&](double v, double lo, double size) {
    return std::clamp(int((v - lo) / size), 0, n - 1);
  };
  auto for_cells = [&](const Segment& s, auto&& f) {
    const int c0 = cell(std::min(s.a.x, s.b.x), box.x0, cw),
              c1 = cell(std::max(s.a.x, s.b.x), box.x0, cw);
    const int r0 = cell(std::min(s.a.y, s.b.y), box.y0, ch),
              r1 = cell(std::max(s.a.y, s.b.y), box.y0, ch);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) f(std::size_t(r) * std::size_t(n) + std::size_t(c));
  };
  std::vector<std::size_t> start(std::size_t(n) * std::size_t(n) + 1, 0);
  for (const Segment& s : segments) for_cells(s, [&](std::size_t k) { ++start[k + 1]; });
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<std::uint32_t> items(start.back());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < segments.size(); ++i)
    for_cells(segments[i], [&](std::size_t k) { items[fill[k]++] = std::uint32_t(i); });

  for (std::size_t k = 0; k + 1 < start.size(); ++k)
    for (std::size_t p = start[k]; p < start[k + 1]; ++p)
      for (std::size_t q = p + 1; q < start[k + 1]; ++q) {
        const Segment& s = segments[items[p]];
        const Segment& t = segments[items[q]];
        const bool adj = adjacent(s, t, mask[s.curve].size());
        if (adj ? !folds_back(s, t) : !segments_meet(s, t)) continue;
        const Segment& hi = s.curve >= t.curve ? s : t;
        const Segment& lo = s.curve >= t.curve ? t : s;
        if (s.curve == t.curve)
          (at / s.curve)
              .fail("mask curve intersects itself: its edges from points " +
                    std::to_string(std::min(s.index, t.index)) + " and " +
                    std::to_string(std::max(s.index, t.index)) + " meet near " + where(hi.a));
        (at / hi.curve)
            .fail("mask curve intersects mask curve " + std::to_string(lo.curve) +
                  " (edges from points " + std::to_string(hi.index) + " and " +
                  std::to_string(lo.index) + " meet near " + where(hi.a) + ")");
      }
}

}  // namespace burin::scene_json
