// Closing the loop on the engine's packing where the spacing varies along the marks
// (docs/tone.md, "Refinement"): Jobard-Lefer keeps a streamline going until it comes within
// d_test = d_sep / 2 of another, so marks that run from dense into sparse hatching stay up to
// twice as close as the spacing field asks and the tone there comes out too dark. Each round
// hatches every layer, measures the ink per cell from the marks and the coverage model's drawn
// width, and scales the spacing by measured / wanted, both blurred as the tone metric blurs.
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"
#include "burin/core/hatch.hpp"
#include "burin/core/tone_refine.hpp"

namespace burin::core {
namespace {

// Separable box blur of radius r cells (twice), edges replicated.
void box_blur(std::vector<double>& v, int cols, int rows, int r) {
  std::vector<double> tmp;
  auto pass = [&](double* p, int n, std::ptrdiff_t stride) {
    tmp.assign(std::size_t(n), 0.0);
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      for (int j = i - r; j <= i + r; ++j) sum += p[std::clamp(j, 0, n - 1) * stride];
      tmp[std::size_t(i)] = sum / (2 * r + 1);
    }
    for (int i = 0; i < n; ++i) p[i * stride] = tmp[std::size_t(i)];
  };
  for (int k = 0; k < 2; ++k) {
    for (int y = 0; y < rows; ++y) pass(&v[std::size_t(y) * cols], cols, 1);
    for (int x = 0; x < cols; ++x) pass(&v[std::size_t(x)], rows, cols);
  }
}

// Ink area per cell (mm^2 / mm^2) of the marks, each segment's drawn width by the model.
std::vector<double> measured_coverage(const HatchingShape& s, const std::vector<Mark>& marks,
                                      const tone::Pen& pen) {
  std::vector<double> ink(std::size_t(s.cols) * std::size_t(s.rows), 0.0);
  for (const Mark& m : marks) {
    double w_max = 0;
    for (const MarkPoint& p : m.points) w_max = std::max(w_max, p.width);
    for (std::size_t j = 0; j + 1 < m.points.size(); ++j) {
      const MarkPoint &a = m.points[j], &b = m.points[j + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double d = tone::drawn_width(0.5 * (a.width + b.width), w_max, pen);
      ink[cell_index(s, {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)})] += len * d;
    }
  }
  const double area = s.cell_w() * s.cell_h();
  for (double& v : ink) v /= area;
  return ink;
}

}  // namespace

void refine_tone_spacing(std::vector<HatchingShape>& layers,
                         const std::vector<std::vector<double>>& wanted,
                         const tone::Settings& settings, double canvas_w, double canvas_h,
                         int rounds) {
  const tone::Settings s = tone::resolved(settings);
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t k = 0; k < layers.size(); ++k) {
      HatchingShape& shape = layers[k];
      Scene one;
      one.canvas_width = canvas_w;
      one.canvas_height = canvas_h;
      one.occlusion = Occlusion::none;
      one.shapes = {shape};
      const std::vector<Mark> marks = hatch_scene(one, HatchOptions{});
      std::vector<double> got = measured_coverage(shape, marks, s.pen);
      std::vector<double> want = wanted[k];
      double widest = 0;
      for (std::size_t i = 0; i < want.size(); ++i)
        if (shape.width.values[i] > 0) widest = std::max(widest, shape.spacing.values[i]);
      const int r =
          std::max(1, int(std::lround(1.5 * widest / std::min(shape.cell_w(), shape.cell_h()))));
      box_blur(got, shape.cols, shape.rows, r);
      box_blur(want, shape.cols, shape.rows, r);
      for (std::size_t i = 0; i < want.size(); ++i) {
        if (!(shape.width.values[i] > 0) || want[i] < 1e-4 || got[i] < 1e-4) continue;
        const double factor = std::clamp(got[i] / want[i], 0.7, 1.5);
        shape.spacing.values[i] =
            std::clamp(shape.spacing.values[i] * factor, 0.05, 2 * s.max_spacing);
      }
    }
  }
}

}  // namespace burin::core
