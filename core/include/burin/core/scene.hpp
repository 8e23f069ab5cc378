// The scene model: hatching shapes as the paper defines them (Section 3) plus their recipe.
#pragma once
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/grid.hpp"

namespace burin {

struct HatchingShape {
  std::string name;
  int pen = 1;                     // pen / layer number (>= 1); plotted one pen after another
  BBox bbox;                       // mm
  int cols = 0, rows = 0;          // field resolution
  ScalarGrid width;                // mm, mark width at each cell centre
  ScalarGrid spacing;              // mm, distance between mark spines (d_sep)
  TensorGrid direction;            // structure tensors
  std::vector<Polyline> mask;      // closed curves, even-odd, may nest, never intersect
  std::vector<Polyline> barriers;  // open polylines
  double step = 0;                 // mm integration step; 0 = smallest spacing in the field
  // Cell geometry helpers.
  double cell_w() const { return bbox.width() / cols; }
  double cell_h() const { return bbox.height() / rows; }
  Vec2 cell_centre(int col, int row) const {
    return {bbox.x0 + (col + 0.5) * cell_w(), bbox.y0 + (row + 0.5) * cell_h()};
  }
};

struct Scene {
  double canvas_width = 210;   // mm
  double canvas_height = 297;  // mm
  std::vector<HatchingShape> shapes;
  std::string source;  // file it was read from, for messages
};

}  // namespace burin
