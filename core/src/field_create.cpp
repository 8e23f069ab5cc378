// Creating a shape (paper 4.1) and growing its grid when mask editing adds area (4.2).
#include <algorithm>
#include <cmath>

#include "burin/core/fields.hpp"

namespace burin::core {
namespace {

void set_grid(HatchingShape& shape, const GridChoice& grid, double canvas_w, double canvas_h) {
  if (grid.cell_mm > 0) {
    set_resolution_by_cell(shape, grid.cell_mm);
  } else if (grid.cols > 0 && grid.rows > 0) {
    shape.cols = grid.cols;
    shape.rows = grid.rows;
  } else {
    set_resolution_by_cell(shape, default_cell_mm(canvas_w, canvas_h));
  }
}

void uniform_fields(HatchingShape& shape, double spacing, double width) {
  shape.width = ScalarGrid(shape.cols, shape.rows, width);
  shape.spacing = ScalarGrid(shape.cols, shape.rows, spacing);
  shape.direction = TensorGrid(shape.cols, shape.rows, Tensor{});  // diagonal
}

}  // namespace

void create_from_strokes(HatchingShape& shape, const Polyline& s0, const Polyline& s1,
                         double spacing, double w0, double w1, const GridChoice& grid,
                         double canvas_w, double canvas_h) {
  Polyline both = s0;
  both.insert(both.end(), s1.begin(), s1.end());
  shape.bbox = bbox_of(both);
  set_grid(shape, grid, canvas_w, canvas_h);
  uniform_fields(shape, spacing, 0.5 * (w0 + w1));
  StrokeConstraints k(shape);
  k.add(shape, s0, w0, w0);
  k.add(shape, s1, w1, w1);
  k.finish();
  TensorChannels ch = split_channels(shape.direction);
  for (std::size_t i = 0; i < k.roles.size(); ++i) {
    if (k.roles[i] != LaplaceRole::known) continue;
    ch.xx[i] = k.xx[i];
    ch.xy[i] = k.xy[i];
    ch.yy[i] = k.yy[i];
    shape.width.values[i] = k.scalar[i];
  }
  solve_grid_laplacian(shape.cols, shape.rows, k.roles,
                       {&ch.xx, &ch.xy, &ch.yy, &shape.width.values});
  join_channels(ch, shape.direction);
  const BBox& b = shape.bbox;
  shape.mask = {Polyline{{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}};
}

void create_from_curve(HatchingShape& shape, const Polyline& curve, double spacing, double width,
                       const GridChoice& grid, double canvas_w, double canvas_h) {
  shape.bbox = bbox_of(curve);
  set_grid(shape, grid, canvas_w, canvas_h);
  uniform_fields(shape, spacing, width);
  shape.mask = {curve};
}

bool expand_to_cover(HatchingShape& shape, const BBox& box) {
  const double cw = shape.cell_w(), ch = shape.cell_h();
  // Whole cells only, so every old cell keeps its exact value (interpolation is the identity).
  auto cells = [](double gap, double size) {
    return gap > 1e-9 * size ? int(std::ceil(gap / size - 1e-9)) : 0;
  };
  const int left = cells(shape.bbox.x0 - box.x0, cw), right = cells(box.x1 - shape.bbox.x1, cw);
  const int top = cells(shape.bbox.y0 - box.y0, ch), bottom = cells(box.y1 - shape.bbox.y1, ch);
  if (left + right + top + bottom == 0) return false;

  HatchingShape out = shape;
  out.cols = shape.cols + left + right;
  out.rows = shape.rows + top + bottom;
  out.bbox = {shape.bbox.x0 - left * cw, shape.bbox.y0 - top * ch, shape.bbox.x1 + right * cw,
              shape.bbox.y1 + bottom * ch};
  out.width = ScalarGrid(out.cols, out.rows, 0.0);
  out.spacing = ScalarGrid(out.cols, out.rows, 0.0);
  out.direction = TensorGrid(out.cols, out.rows, Tensor{});
  std::vector<LaplaceRole> roles(out.width.size(), LaplaceRole::unknown);
  for (int r = 0; r < shape.rows; ++r)
    for (int c = 0; c < shape.cols; ++c) {
      const int nc = c + left, nr = r + top;
      out.width.at(nc, nr) = shape.width.at(c, r);
      out.spacing.at(nc, nr) = shape.spacing.at(c, r);
      out.direction.at(nc, nr) = shape.direction.at(c, r);
      roles[std::size_t(nr) * std::size_t(out.cols) + std::size_t(nc)] = LaplaceRole::known;
    }
  // Only the old box's border cells touch unknowns, so they are the effective constraints.
  TensorChannels chs = split_channels(out.direction);
  solve_grid_laplacian(out.cols, out.rows, roles,
                       {&out.width.values, &out.spacing.values, &chs.xx, &chs.xy, &chs.yy});
  join_channels(chs, out.direction);
  // Choppiness and opacity: the new cells take the nearest old cell's value.
  for (ScalarGrid HatchingShape::*g : {&HatchingShape::choppiness, &HatchingShape::opacity})
    if (!(shape.*g).values.empty()) {
      out.*g = ScalarGrid(out.cols, out.rows, 0.0);
      for (int r = 0; r < out.rows; ++r)
        for (int c = 0; c < out.cols; ++c)
          (out.*g).at(c, r) = (shape.*g).at(std::clamp(c - left, 0, shape.cols - 1),
                                            std::clamp(r - top, 0, shape.rows - 1));
    }
  shape = std::move(out);
  return true;
}

}  // namespace burin::core
