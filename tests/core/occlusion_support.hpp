// Helpers for the occlusion tests: scenes of discs and rectangles as JSON, and the geometry to
// judge marks with. The inside test here is a plain crossing count of its own, independent of
// the engine's mask test and of CGAL, so the two cannot share a mistake.
#pragma once
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/mark.hpp"
#include "shape_builder.hpp"  // circle(), rectangle()

namespace burin::test {

using nlohmann::json;

inline json curve_json(const Polyline& c) {
  json out = json::array();
  for (Vec2 p : c) out.push_back({p.x, p.y});
  return out;
}

// A shape object with uniform fields over its mask's bounding box.
inline json shape_json(const std::string& name, const std::vector<Polyline>& mask, double spacing,
                       double degrees) {
  json m = json::array();
  for (const Polyline& c : mask) m.push_back(curve_json(c));
  return {
      {"name", name}, {"mask", m}, {"width", 0.3}, {"spacing", spacing}, {"direction", degrees}};
}

inline json scene_json(const std::vector<json>& shapes) {
  return {{"burin", 1}, {"canvas", {{"width", 200}, {"height", 200}}}, {"shapes", shapes}};
}

// Even-odd crossing count (W. R. Franklin's pnpoly) over closed curves.
inline bool inside(Vec2 p, const std::vector<Polyline>& curves) {
  bool in = false;
  for (const Polyline& c : curves)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      if ((c[i].y > p.y) != (c[j].y > p.y) &&
          p.x < (c[j].x - c[i].x) * (p.y - c[i].y) / (c[j].y - c[i].y) + c[i].x)
        in = !in;
  return in;
}

inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
  return distance(p, a + ab * t);
}

// Distance (mm) from p to the nearest edge of the closed curves.
inline double outline_distance(Vec2 p, const std::vector<Polyline>& curves) {
  double best = 1e300;
  for (const Polyline& c : curves)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      best = std::min(best, segment_distance(p, c[j], c[i]));
  return best;
}

// Points along a mark's spine: its vertices and three points inside each segment, so a
// segment that jumps across a region is caught too.
inline std::vector<Vec2> spine_samples(const core::Mark& m) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Vec2 b{m.points[i].x, m.points[i].y};
    if (i > 0) {
      const Vec2 a{m.points[i - 1].x, m.points[i - 1].y};
      for (double t : {0.25, 0.5, 0.75}) out.push_back(a + (b - a) * t);
    }
    out.push_back(b);
  }
  return out;
}

// Distance from p to the nearest spine segment of the marks of shape `index`.
inline double mark_distance(Vec2 p, const std::vector<core::Mark>& marks, int index) {
  double best = 1e300;
  for (const core::Mark& m : marks) {
    if (m.shape_index != index) continue;
    for (std::size_t i = 1; i < m.points.size(); ++i)
      best = std::min(best, segment_distance(p, {m.points[i - 1].x, m.points[i - 1].y},
                                             {m.points[i].x, m.points[i].y}));
  }
  return best;
}

// How deep into the region `curves` grown by `halo` mm the marks of shape `index` reach, in mm
// (0 when they stay out; points on the grown outline itself count as out).
inline double worst_intrusion(const std::vector<core::Mark>& marks, int index,
                              const std::vector<Polyline>& curves, double halo) {
  double worst = 0;
  for (const core::Mark& m : marks) {
    if (m.shape_index != index) continue;
    for (Vec2 p : spine_samples(m)) {
      const double d = outline_distance(p, curves);
      worst = std::max(worst, inside(p, curves) ? d + halo : halo - d);
    }
  }
  return worst;
}

inline std::size_t marks_of(const std::vector<core::Mark>& marks, int index) {
  return std::size_t(std::count_if(marks.begin(), marks.end(),
                                   [&](const core::Mark& m) { return m.shape_index == index; }));
}

}  // namespace burin::test
