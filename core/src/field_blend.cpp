// Blend strokes (paper 5.1) and multi-dir (5.2): the two operations that respect barriers.
#include <algorithm>
#include <cmath>

#include "burin/core/dead_grid.hpp"
#include "burin/core/fields.hpp"

namespace burin::core {

double blend_falloff(double d, double radius) {
  if (!(d < radius)) return 0;
  const double x = d / radius;
  return 1 - x * x * (3 - 2 * x);  // 1 - smoothstep: flat at the stroke, flat at the radius
}

std::vector<std::uint8_t> compute_dead_cells(const HatchingShape& shape, std::uint8_t splits) {
  std::vector<std::uint8_t> dead(std::size_t(shape.cols) * std::size_t(shape.rows), 0);
  for (std::size_t k = 0; k < shape.barriers.size(); ++k) {
    const Polyline& barrier = shape.barriers[k];
    if (k < shape.barrier_roles.size() && (shape.barrier_roles[k].flags & splits) == 0) continue;
    for (std::size_t i = 1; i < barrier.size(); ++i)
      dda_cells(barrier[i - 1], barrier[i], shape.bbox, shape.cols, shape.rows, [&](int c, int r) {
        dead[std::size_t(r) * std::size_t(shape.cols) + std::size_t(c)] = 1;
      });
  }
  return dead;
}

void apply_blend(HatchingShape& shape, const Blend& b) {
  StrokeConstraints k(shape);
  k.add(shape, b.stroke, b.value0, b.value1);
  k.finish();
  // Only the barriers that split the field this blend changes stop it.
  const std::vector<std::uint8_t> dead =
      compute_dead_cells(shape, b.field == FillField::width     ? kSplitsWidth
                                : b.field == FillField::spacing ? kSplitsSpacing
                                                                : kSplitsDirection);
  std::vector<std::uint8_t> seeds(k.roles.size(), 0);
  for (std::size_t i = 0; i < seeds.size(); ++i) seeds[i] = k.roles[i] == LaplaceRole::known;
  const bool barriers = std::find(dead.begin(), dead.end(), 1) != dead.end();
  const std::vector<double> dist =
      barriers
          ? distance_dijkstra(shape.cols, shape.rows, shape.cell_w(), shape.cell_h(), seeds, dead)
          : distance_two_pass(shape.cols, shape.rows, shape.cell_w(), shape.cell_h(), seeds);

  // The alternate field: a plain grid-Laplacian (dead cells included, as in the paper).
  const bool is_dir = b.field == FillField::direction;
  ScalarGrid& scalar = b.field == FillField::width ? shape.width : shape.spacing;
  TensorChannels alt_dir = split_channels(shape.direction);
  std::vector<double> alt = is_dir ? std::vector<double>{} : scalar.values;
  for (std::size_t i = 0; i < k.roles.size(); ++i) {
    if (k.roles[i] != LaplaceRole::known) continue;
    if (is_dir) {
      alt_dir.xx[i] = k.xx[i];
      alt_dir.xy[i] = k.xy[i];
      alt_dir.yy[i] = k.yy[i];
    } else {
      alt[i] = k.scalar[i];
    }
  }
  if (is_dir)
    solve_grid_laplacian(shape.cols, shape.rows, k.roles, {&alt_dir.xx, &alt_dir.xy, &alt_dir.yy});
  else
    solve_grid_laplacian(shape.cols, shape.rows, k.roles, {&alt});

  for (std::size_t i = 0; i < dist.size(); ++i) {
    if (dead[i]) continue;  // dead cells are unchanged
    const double a = b.alpha * blend_falloff(dist[i], b.radius);
    if (!(a > 0)) continue;
    if (is_dir)
      shape.direction.values[i] =
          mix(shape.direction.values[i], Tensor{alt_dir.xx[i], alt_dir.xy[i], alt_dir.yy[i]}, a);
    else
      scalar.values[i] += a * (alt[i] - scalar.values[i]);
  }
}

LaplaceResult apply_multi_dir(HatchingShape& shape, const std::vector<Polyline>& guides) {
  StrokeConstraints k(shape);
  for (const Polyline& g : guides) k.add(shape, g, 0, 0);
  k.finish();
  const std::vector<std::uint8_t> dead = compute_dead_cells(shape, kSplitsDirection);
  TensorChannels ch = split_channels(shape.direction);
  for (std::size_t i = 0; i < k.roles.size(); ++i) {
    if (dead[i]) {
      k.roles[i] = LaplaceRole::excluded;  // left out of the system; keeps its value
    } else if (k.roles[i] == LaplaceRole::known) {
      ch.xx[i] = k.xx[i];
      ch.xy[i] = k.xy[i];
      ch.yy[i] = k.yy[i];
    }
  }
  const LaplaceResult result =
      solve_grid_laplacian(shape.cols, shape.rows, k.roles, {&ch.xx, &ch.xy, &ch.yy});
  join_channels(ch, shape.direction);
  return result;
}

}  // namespace burin::core
