// Simple, linear and radial fills on width, spacing or direction (paper 4.3): every value
// becomes an alpha-weighted mix of its old value and a fill value. No Laplacian involved.
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"

namespace burin::core {
namespace {

// Gradient parameter in [0, 1] of a cell centre: 0 for simple fills.
double gradient_t(const Fill& f, Vec2 p) {
  const Vec2 d = f.end - f.start;
  const double len2 = dot(d, d);
  if (f.kind == FillKind::simple || !(len2 > 0)) return 0;
  if (f.kind == FillKind::linear) return std::clamp(dot(p - f.start, d) / len2, 0.0, 1.0);
  return std::clamp(distance(p, f.start) / std::sqrt(len2), 0.0, 1.0);
}

Vec2 end_tangent(const Polyline& s, bool at_start) {
  // First non-degenerate segment from the chosen end.
  const std::size_t n = s.size();
  for (std::size_t i = 1; i < n; ++i) {
    const Vec2 d = at_start ? s[i] - s[i - 1] : s[n - i] - s[n - i - 1];
    if (length(d) > 0) return d;
  }
  return {1, 1};
}

// Fill tensor for a direction fill at p; false when undefined there (radial centre).
bool direction_value(const Fill& f, Vec2 p, double t, Tensor& out) {
  switch (f.kind) {
    case FillKind::simple:
      out = tensor_of(f.stroke.back() - f.stroke.front());
      return true;
    case FillKind::linear:
      out = mix(tensor_of(end_tangent(f.stroke, true)), tensor_of(end_tangent(f.stroke, false)), t);
      return true;
    case FillKind::radial: {
      const Vec2 v = p - f.stroke.front();
      if (!(length(v) > 1e-12)) return false;
      out = tensor_of(f.mode == RadialMode::source ? v : Vec2{-v.y, v.x});
      return true;
    }
  }
  return false;
}

}  // namespace

ScalarGrid& scalar_target(HatchingShape& shape, FillField field) {
  const std::size_t cells = std::size_t(shape.cols) * std::size_t(shape.rows);
  auto made = [&](ScalarGrid& g, double neutral) -> ScalarGrid& {
    if (g.size() != cells) g = ScalarGrid(shape.cols, shape.rows, neutral);
    return g;
  };
  switch (field) {
    case FillField::spacing:
      return shape.spacing;
    case FillField::choppiness:
      return made(shape.choppiness, 0.0);
    case FillField::opacity:
      return made(shape.opacity, 1.0);
    default:
      return shape.width;
  }
}

void apply_fill(HatchingShape& shape, const Fill& f) {
  for (int r = 0; r < shape.rows; ++r)
    for (int c = 0; c < shape.cols; ++c) {
      const Vec2 p = shape.cell_centre(c, r);
      const double t = gradient_t(f, p);
      const double alpha = f.alpha0 + t * (f.alpha1 - f.alpha0);
      if (f.field == FillField::direction) {
        Tensor value;
        if (direction_value(f, p, t, value))
          shape.direction.at(c, r) = mix(shape.direction.at(c, r), value, alpha);
        continue;
      }
      ScalarGrid& g = scalar_target(shape, f.field);
      const double value = f.value0 + t * (f.value1 - f.value0);
      g.at(c, r) += alpha * (value - g.at(c, r));
    }
}

}  // namespace burin::core
