// Tensor arithmetic, grid sampling and resampling, stroke constraints (see fields.hpp).
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"

namespace burin::core {

Tensor tensor_of(Vec2 d) {
  const double len = length(d);
  if (!(len > 0)) return Tensor{};
  const double x = d.x / len, y = d.y / len;
  return Tensor{x * x, x * y, y * y};
}

double tensor_angle(const Tensor& t) {
  return 0.5 * std::atan2(2 * t.xy, t.xx - t.yy);
}

Tensor rotate_tensor(const Tensor& t, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return Tensor{c * c * t.xx - 2 * c * s * t.xy + s * s * t.yy,
                c * s * t.xx + (c * c - s * s) * t.xy - c * s * t.yy,
                s * s * t.xx + 2 * c * s * t.xy + c * c * t.yy};
}

Tensor mix(const Tensor& a, const Tensor& b, double alpha) {
  return Tensor{a.xx + alpha * (b.xx - a.xx), a.xy + alpha * (b.xy - a.xy),
                a.yy + alpha * (b.yy - a.yy)};
}

BBox bbox_of(const Polyline& points) {
  BBox b{points.front().x, points.front().y, points.front().x, points.front().y};
  for (Vec2 p : points) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

BBox bbox_of(const std::vector<Polyline>& curves) {
  BBox b{1e300, 1e300, -1e300, -1e300};
  for (const Polyline& c : curves)
    for (Vec2 p : c)
      b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
  return b;
}

void set_resolution_by_cell(HatchingShape& shape, double cell_mm) {
  // A field finer than this is never needed and a huge shape must not ask for billions of
  // cells: the cell grows until the longer side has at most kMaxFieldCellsPerSide cells.
  const double longer = std::max(shape.bbox.width(), shape.bbox.height());
  if (!(cell_mm > 0) || !std::isfinite(cell_mm)) cell_mm = longer;
  cell_mm = std::max(cell_mm, longer / kMaxFieldCellsPerSide);
  const auto cells = [&](double side) {
    if (!(side > 0) || !std::isfinite(side) || !(cell_mm > 0)) return 1;
    return int(std::clamp(std::lround(side / cell_mm), 1L, long(kMaxFieldCellsPerSide)));
  };
  shape.cols = cells(shape.bbox.width());
  shape.rows = cells(shape.bbox.height());
}

std::size_t cell_index(const HatchingShape& shape, Vec2 p) {
  const int c =
      std::clamp(int(std::floor((p.x - shape.bbox.x0) / shape.cell_w())), 0, shape.cols - 1);
  const int r =
      std::clamp(int(std::floor((p.y - shape.bbox.y0) / shape.cell_h())), 0, shape.rows - 1);
  return std::size_t(r) * std::size_t(shape.cols) + std::size_t(c);
}

namespace {

// Bilinear weights of p among the cell centres of a cols x rows grid over box, clamped.
struct Bilinear {
  int c0, c1, r0, r1;
  double fx, fy;
  Bilinear(int cols, int rows, const BBox& box, Vec2 p) {
    const double u = std::clamp((p.x - box.x0) / (box.width() / cols) - 0.5, 0.0, cols - 1.0);
    const double v = std::clamp((p.y - box.y0) / (box.height() / rows) - 0.5, 0.0, rows - 1.0);
    c0 = int(std::floor(u));
    r0 = int(std::floor(v));
    c1 = std::min(c0 + 1, cols - 1);
    r1 = std::min(r0 + 1, rows - 1);
    fx = u - c0;
    fy = v - r0;
  }
  template <class T, class Mix>
  T apply(const Grid<T>& g, Mix&& lerp) const {
    return lerp(lerp(g.at(c0, r0), g.at(c1, r0), fx), lerp(g.at(c0, r1), g.at(c1, r1), fx), fy);
  }
};

}  // namespace

double sample_bilinear(const ScalarGrid& g, const BBox& box, Vec2 p) {
  return Bilinear(g.cols, g.rows, box, p).apply(g, [](double a, double b, double t) {
    return a + t * (b - a);
  });
}

Tensor sample_bilinear(const TensorGrid& g, const BBox& box, Vec2 p) {
  return Bilinear(g.cols, g.rows, box, p).apply(g, [](const Tensor& a, const Tensor& b, double t) {
    return mix(a, b, t);
  });
}

void resample_fields(HatchingShape& shape, int cols, int rows) {
  HatchingShape out = shape;
  out.cols = cols;
  out.rows = rows;
  out.width = ScalarGrid(cols, rows, 0.0);
  out.spacing = ScalarGrid(cols, rows, 0.0);
  out.direction = TensorGrid(cols, rows, Tensor{});
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Vec2 p = out.cell_centre(c, r);
      out.width.at(c, r) = sample_bilinear(shape.width, shape.bbox, p);
      out.spacing.at(c, r) = sample_bilinear(shape.spacing, shape.bbox, p);
      out.direction.at(c, r) = sample_bilinear(shape.direction, shape.bbox, p);
    }
  for (ScalarGrid HatchingShape::*g : {&HatchingShape::choppiness, &HatchingShape::opacity})
    if (!(shape.*g).values.empty()) {
      out.*g = ScalarGrid(cols, rows, 0.0);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          (out.*g).at(c, r) = sample_bilinear(shape.*g, shape.bbox, out.cell_centre(c, r));
    }
  shape = std::move(out);
}

StrokeConstraints::StrokeConstraints(const HatchingShape& shape) {
  const std::size_t n = std::size_t(shape.cols) * std::size_t(shape.rows);
  roles.assign(n, LaplaceRole::unknown);
  xx.assign(n, 0);
  xy.assign(n, 0);
  yy.assign(n, 0);
  scalar.assign(n, 0);
  count.assign(n, 0);
}

void StrokeConstraints::add(const HatchingShape& shape, const Polyline& stroke, double s0,
                            double s1) {
  double total = 0;
  for (std::size_t i = 1; i < stroke.size(); ++i) total += distance(stroke[i - 1], stroke[i]);
  if (!(total > 0)) return;
  const double step = 0.25 * std::min(shape.cell_w(), shape.cell_h());
  auto put = [&](Vec2 p, const Tensor& t, double along) {
    if (!shape.bbox.contains(p)) return;  // only the part of the stroke over the grid counts
    const std::size_t i = cell_index(shape, p);
    roles[i] = LaplaceRole::known;
    xx[i] += t.xx;
    xy[i] += t.xy;
    yy[i] += t.yy;
    scalar[i] += s0 + (s1 - s0) * (along / total);
    count[i] += 1;
  };
  double along = 0;
  for (std::size_t i = 1; i < stroke.size(); ++i) {
    const Vec2 a = stroke[i - 1], b = stroke[i];
    const double len = distance(a, b);
    if (!(len > 0)) continue;
    const Tensor t = tensor_of(b - a);
    const int steps = std::max(1, int(std::ceil(len / step)));
    for (int k = 0; k < steps; ++k) {
      const double f = double(k) / steps;
      put(a + (b - a) * f, t, along + len * f);
    }
    along += len;
    if (i + 1 == stroke.size()) put(b, t, total);
  }
}

void StrokeConstraints::finish() {
  for (std::size_t i = 0; i < count.size(); ++i) {
    if (count[i] <= 0) continue;
    xx[i] /= count[i];
    xy[i] /= count[i];
    yy[i] /= count[i];
    scalar[i] /= count[i];
    count[i] = 1;
  }
}

void multiply_field(ScalarGrid& field, double factor) {
  for (double& v : field.values) v *= factor;
}

std::vector<HatchingShape> crosshatch_copies(const HatchingShape& shape, double alpha_radians,
                                             int layers) {
  std::vector<HatchingShape> copies;
  for (int i = 1; i <= layers; ++i) {
    HatchingShape copy = shape;
    copy.name = shape.name + "#" + std::to_string(i);
    const double angle = alpha_radians * i / layers;
    for (Tensor& t : copy.direction.values) t = rotate_tensor(t, angle);
    copies.push_back(std::move(copy));
  }
  return copies;
}

}  // namespace burin::core

namespace burin::core {

TensorChannels split_channels(const TensorGrid& g) {
  TensorChannels ch;
  ch.xx.reserve(g.size());
  ch.xy.reserve(g.size());
  ch.yy.reserve(g.size());
  for (const Tensor& t : g.values) {
    ch.xx.push_back(t.xx);
    ch.xy.push_back(t.xy);
    ch.yy.push_back(t.yy);
  }
  return ch;
}

void join_channels(const TensorChannels& ch, TensorGrid& g) {
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = Tensor{ch.xx[i], ch.xy[i], ch.yy[i]};
}

}  // namespace burin::core
