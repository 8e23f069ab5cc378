// Direction from a tone target: the edge-tangent flow of its structure tensor (Knutsson 1989,
// the tensor form the paper's direction fields use), so marks follow contours in the picture.
#include <algorithm>
#include <cmath>

#include "burin/core/tone_target.hpp"

namespace burin::core {

void direction_from_tone(HatchingShape& shape, const ToneTarget& target, double sigma_mm) {
  const GreyImage& img = target.tone;
  const int w = img.width, h = img.height;
  if (w < 2 || h < 2) return;  // a constant has no edges
  const double px_w = target.place.width() / w, px_h = target.place.height() / h;
  // Per-pixel gradient products (darkness per mm), central differences clamped at the border.
  GreyImage jxx{w, h, {}}, jxy{w, h, {}}, jyy{w, h, {}};
  const std::size_t n = std::size_t(w) * std::size_t(h);
  jxx.darkness.resize(n);
  jxy.darkness.resize(n);
  jyy.darkness.resize(n);
  auto at = [&](int x, int y) {
    return img.darkness[std::size_t(std::clamp(y, 0, h - 1)) * std::size_t(w) +
                        std::size_t(std::clamp(x, 0, w - 1))];
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double gx = (at(x + 1, y) - at(x - 1, y)) / (2 * px_w);
      const double gy = (at(x, y + 1) - at(x, y - 1)) / (2 * px_h);
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      jxx.darkness[i] = gx * gx;
      jxy.darkness[i] = gx * gy;
      jyy.darkness[i] = gy * gy;
    }
  // Smoothed over the cell grown by sigma, then turned 90 degrees: the major eigenvector of
  // the tensor is across the edge, the hatching runs along it.
  for (int r = 0; r < shape.rows; ++r)
    for (int c = 0; c < shape.cols; ++c) {
      const Vec2 p = shape.cell_centre(c, r);
      if (!target.place.contains(p)) continue;
      const double rx = 0.5 * shape.cell_w() + sigma_mm, ry = 0.5 * shape.cell_h() + sigma_mm;
      const BBox box{p.x - rx, p.y - ry, p.x + rx, p.y + ry};
      const double a = image_mean(jxx, target.place, box), b = image_mean(jxy, target.place, box),
                   d = image_mean(jyy, target.place, box);
      const double trace = a + d;
      if (!(trace > 1e-12)) continue;
      const double coherence = std::sqrt((a - d) * (a - d) + 4 * b * b) / trace;
      const double across = 0.5 * std::atan2(2 * b, a - d);
      const Vec2 along{-std::sin(across), std::cos(across)};
      Tensor& t = shape.direction.at(c, r);
      t = mix(t, tensor_of(along), std::clamp(coherence, 0.0, 1.0));
    }
}

}  // namespace burin::core
