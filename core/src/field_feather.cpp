// Soft masks (paper Section 8.3: "give hatching shapes soft rather than hard masks"): the
// opacity at each cell centre scaled by its depth inside the mask over the feather width, so
// the tone fades linearly from nothing at the edge to full `width` mm inside. The engine
// carries the fade by the marks' length (docs/engine.md, "Choppiness and soft masks").
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"

namespace burin::core {
namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + d * t);
}

// Depth of p inside the mask (even-odd, closing edges implicit): the distance to the nearest
// edge, 0 outside.
double depth(const std::vector<Polyline>& mask, Vec2 p) {
  bool inside = false;
  double nearest = 1e300;
  for (const Polyline& c : mask)
    for (std::size_t i = 0, n = c.size(); i < n; ++i) {
      const Vec2 a = c[i], b = c[(i + 1) % n];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x))
        inside = !inside;
      nearest = std::min(nearest, segment_distance(p, a, b));
    }
  return inside ? nearest : 0.0;
}

}  // namespace

void apply_feather(HatchingShape& shape, double width) {
  ScalarGrid& opacity = scalar_target(shape, FillField::opacity);
  for (int r = 0; r < shape.rows; ++r)
    for (int c = 0; c < shape.cols; ++c)
      opacity.at(c, r) *= std::clamp(depth(shape.mask, shape.cell_centre(c, r)) / width, 0.0, 1.0);
}

}  // namespace burin::core
