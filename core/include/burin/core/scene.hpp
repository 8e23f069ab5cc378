// The scene model: hatching shapes as the paper defines them (Section 3) plus their recipe.
#pragma once
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/barrier_role.hpp"
#include "burin/core/grid.hpp"

namespace burin::core {

struct HatchingShape {
  std::string name;
  int pen = 1;             // pen / layer number (>= 1); plotted one pen after another
  BBox bbox;               // mm
  int cols = 0, rows = 0;  // field resolution
  ScalarGrid width;        // mm, mark width at each cell centre
  ScalarGrid spacing;      // mm, distance between mark spines (d_sep)
  TensorGrid direction;    // structure tensors
  // Paper Section 8.3's augmentations, each empty (none) or cols x rows once the scene is
  // loaded (docs/engine.md, "Choppiness and soft masks"):
  ScalarGrid choppiness;       // 0 continuous marks .. kMaxChoppiness: marks cut into dashes
  ScalarGrid opacity;          // 1 full tone .. 0 none: ink per unit length of mark (soft masks)
  std::vector<Polyline> mask;  // closed curves, even-odd, may nest, never intersect
  std::vector<Polyline> barriers;  // open polylines
  // Empty (every barrier the paper's: stops streamlines, splits every field) or one per barrier.
  std::vector<BarrierRole> barrier_roles;
  double step = 0;  // mm integration step; 0 = smallest spacing in the field
  // Paint order (resolve_occlusion): shapes later in the scene cover the ones before them.
  int paint_layer = -1;  // index of the scene-file shape it came from (crosshatch copies share
                         // it); -1: a layer of its own
  bool occludes = true;  // false: sits on top without knocking out what is below (a veil)
  double halo = 0;       // mm of paper kept between this shape's outline and the marks below
  // Its marks' passes follow the local width (Mark::passes_follow_width): tone shapes, whose
  // width carries the tone along each mark (docs/tone.md).
  bool passes_follow_width = false;
  // Cell geometry helpers.
  double cell_w() const { return bbox.width() / cols; }
  double cell_h() const { return bbox.height() / rows; }
  Vec2 cell_centre(int col, int row) const {
    return {bbox.x0 + (col + 0.5) * cell_w(), bbox.y0 + (row + 0.5) * cell_h()};
  }
};

// A stroke of an SVG drawing (auto mode): drawn by the pen along `points` at `width` mm, the
// width emulated by passes as for a mark. Already cut by its dashes, its clip path and the
// fills painted over it.
struct PenLine {
  std::string name;  // the element it came from, for marks files and messages
  int pen = 1;
  double width = 0.3;  // mm
  Polyline points;     // mm, at least 2; a closed outline repeats its first point
};

enum class Occlusion { paint_order, none };

struct Scene {
  double canvas_width = 210;   // mm
  double canvas_height = 297;  // mm
  Occlusion occlusion = Occlusion::paint_order;
  std::vector<HatchingShape> shapes;
  std::vector<PenLine> lines;         // plotted after the shapes' marks, in paint order
  std::vector<std::string> warnings;  // for the user, said once by the command that loaded it
  std::string source;                 // file it was read from, for messages
};

// Knock-out by paint order (docs/scene-format.md, "Occlusion"): each shape's mask becomes its
// mask minus the masks (grown by their halo) of every occluding shape painted after it in
// another paint layer. Fields, bbox and barriers stay as they are; a shape covered completely
// is left with no mask curves and gets no marks. Does nothing for Occlusion::none.
// Precondition: every mask is valid (the loaders check it).
void resolve_occlusion(Scene& scene);

}  // namespace burin::core
