// Tone targets sampled into a shape's fields (burin/core/tone_target.hpp).
#include "burin/core/tone_target.hpp"

#include "burin/core/tone_refine.hpp"

#include <algorithm>
#include <cmath>

namespace burin::core {

std::vector<double> tone_on_grid(const HatchingShape& shape, const ToneTarget& target) {
  std::vector<double> out(std::size_t(shape.cols) * std::size_t(shape.rows), 0.0);
  for (int r = 0; r < shape.rows; ++r)
    for (int c = 0; c < shape.cols; ++c) {
      const Vec2 centre = shape.cell_centre(c, r);
      if (!target.place.contains(centre)) continue;  // off the picture: paper white
      const double ax = shape.bbox.x0 + c * shape.cell_w(), ay = shape.bbox.y0 + r * shape.cell_h();
      const BBox cell{std::max(ax, target.place.x0), std::max(ay, target.place.y0),
                      std::min(ax + shape.cell_w(), target.place.x1),
                      std::min(ay + shape.cell_h(), target.place.y1)};
      out[std::size_t(r) * std::size_t(shape.cols) + std::size_t(c)] =
          std::clamp(image_mean(target.tone, target.place, cell), 0.0, 1.0);
    }
  return out;
}

double tone_layer_angle(int k, const std::vector<double>& angles) {
  if (std::size_t(k) < angles.size()) return angles[std::size_t(k)];
  // Each new layer halves the largest gap left between the directions so far: 0, 90, 45, 135,
  // 22.5, 112.5, 67.5, 157.5, ...
  static constexpr double kSequence[] = {0, 90, 45, 135, 22.5, 112.5, 67.5, 157.5};
  constexpr int n = int(sizeof(kSequence) / sizeof(kSequence[0]));
  return kSequence[k % n] + 11.25 * (k / n);
}

std::vector<HatchingShape> apply_tone(const HatchingShape& input, const ToneTarget& target,
                                      const ToneOptions& options) {
  HatchingShape shape = input;
  if (options.cell > 0) {
    const int cols = std::max(1, int(std::lround(shape.bbox.width() / options.cell)));
    const int rows = std::max(1, int(std::lround(shape.bbox.height() / options.cell)));
    resample_fields(shape, cols, rows);
  }
  if (options.image_direction) direction_from_tone(shape, target, options.direction_sigma);
  // The planner draws a tone shape's passes following the local width (docs/planning.md,
  // "Passes that follow the width"), so the ink follows the width along each mark; the model
  // (refinement included) counts the ink so drawn.
  shape.passes_follow_width = true;
  tone::Settings settings = tone::resolved(options.settings);
  settings.pen.follow_width = true;
  const std::vector<double> tones = tone_on_grid(shape, target);
  int layers = 0;
  for (double t : tones) layers = std::max(layers, tone::layers_for(t, settings));
  layers = std::max(layers, 1);
  std::vector<HatchingShape> out(std::size_t(layers), shape);
  std::vector<std::vector<double>> wanted(std::size_t(layers),
                                          std::vector<double>(tones.size(), 0.0));
  for (int k = 0; k < layers; ++k) {
    HatchingShape& s = out[std::size_t(k)];
    if (k > 0) s.name = shape.name + "#" + std::to_string(k);
    const double angle = tone_layer_angle(k, options.angles);
    if (angle != 0)
      for (Tensor& t : s.direction.values) t = rotate_tensor(t, angle * M_PI / 180);
    for (std::size_t i = 0; i < tones.size(); ++i) {
      const tone::Hatch h = tone::hatch_for(tones[i], settings);
      s.spacing.values[i] = h.spacing;
      // Where this layer is not needed its width is minus a nib, not 0: the engine interpolates
      // the width between cell centres, and from 0 it would rise over a whole cell to the next
      // cell's width, every bit of it drawn a full nib wide by a real pen (docs/tone.md,
      // "Where a layer ends"). From minus a nib it crosses 0 at the cell's edge.
      s.width.values[i] = k < h.layers && h.width > 0 ? h.width : -settings.pen.nib;
      if (k < h.layers)
        wanted[std::size_t(k)][i] =
            tone::layer_coverage(tone::drawn_width(h.width, h.width, settings.pen), h.spacing);
    }
  }
  if (options.refine > 0)
    refine_tone_spacing(out, wanted, settings, options.canvas_width, options.canvas_height,
                        options.refine);
  return out;
}

}  // namespace burin::core
