// Thin floating-point DDA rasterization of barrier segments onto a shape's grid (paper 6.4):
// step one cell width along the segment, then cap off with a step of at most one cell width,
// visiting the cell of every sample. Shared by the engine (dead/collider grids) and the field
// operations (blend-stroke Dijkstra, multi-dir). Header-only, allocation-free, freestanding.
#pragma once
#include <algorithm>
#include <cmath>
#include "burin/base/vec2.hpp"

namespace burin::core {

// Calls visit(col, row) for each grid cell the segment a-b rasterizes to (cells outside the
// grid are skipped; a cell may be visited twice in a row only if the segment is shorter than
// one cell). Grid: cols x rows cells over bbox.
template <class Visit>
void dda_cells(Vec2 a, Vec2 b, const BBox& bbox, int cols, int rows, Visit&& visit) {
  const double cw = bbox.width() / cols, ch = bbox.height() / rows;
  // Work in cell units so that "one cell width" is 1 along the dominant axis.
  const double ax = (a.x - bbox.x0) / cw, ay = (a.y - bbox.y0) / ch;
  const double bx = (b.x - bbox.x0) / cw, by = (b.y - bbox.y0) / ch;
  const double dx = bx - ax, dy = by - ay;
  const double len = std::max(std::fabs(dx), std::fabs(dy));
  const int full_steps = static_cast<int>(std::floor(len));
  int last_c = -1, last_r = -1;
  auto emit = [&](double x, double y) {
    const int c = static_cast<int>(std::floor(x)), r = static_cast<int>(std::floor(y));
    if (c == last_c && r == last_r) return;
    last_c = c;
    last_r = r;
    if (c >= 0 && r >= 0 && c < cols && r < rows) visit(c, r);
  };
  emit(ax, ay);
  if (len <= 0) return;
  const double sx = dx / len, sy = dy / len;
  for (int i = 1; i <= full_steps; ++i) emit(ax + sx * i, ay + sy * i);
  emit(bx, by);  // the capping step, at most one cell width
}

}  // namespace burin::core
