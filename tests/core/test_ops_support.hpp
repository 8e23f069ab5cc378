// Small builders shared by the operations tests.
#pragma once
#include <cmath>
#include <numbers>

#include "burin/core/fields.hpp"
#include "shape_builder.hpp"

namespace burin::test {

inline core::HatchingShape grid_shape(BBox box, int cols, int rows, double width = 0.5,
                                      double spacing = 2.0, core::Tensor dir = core::Tensor{}) {
  core::HatchingShape s;
  s.name = "s";
  s.bbox = box;
  s.cols = cols;
  s.rows = rows;
  s.width = core::ScalarGrid(cols, rows, width);
  s.spacing = core::ScalarGrid(cols, rows, spacing);
  s.direction = core::TensorGrid(cols, rows, dir);
  s.mask = {Polyline{{box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}}};
  return s;
}

// circle(centre, r, n) comes from shape_builder.hpp: a regular n-gon, vertices at k * 360/n deg.
inline double ngon_area(double r, int n) {
  return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
}

// Difference of two undirected angles, in (-pi/2, pi/2].
inline double angle_diff(double a, double b) {
  double d = std::fmod(a - b, std::numbers::pi);
  if (d > std::numbers::pi / 2) d -= std::numbers::pi;
  if (d <= -std::numbers::pi / 2) d += std::numbers::pi;
  return d;
}

}  // namespace burin::test
