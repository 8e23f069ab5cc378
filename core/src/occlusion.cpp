// Scene resolution after the ops replay: knock-out by paint order. The Booleans are CGAL's
// (mask_boolean.cpp); this walks the shapes from the top of the page down.
#include <cstddef>

#include "burin/core/mask_boolean.hpp"
#include "burin/core/scene.hpp"

namespace burin::core {

void resolve_occlusion(Scene& scene) {
  if (scene.occlusion == Occlusion::none) return;
  std::vector<HatchingShape>& shapes = scene.shapes;
  PaintedRegion above;
  // One paint layer at a time (a shape and its crosshatch copies): its members are cut by what
  // lies above the layer, never by each other, and only then join the painted region.
  std::size_t end = shapes.size();
  while (end > 0) {
    std::size_t begin = end - 1;
    const int layer = shapes[end - 1].paint_layer;
    while (begin > 0 && layer >= 0 && shapes[begin - 1].paint_layer == layer) --begin;
    std::vector<std::vector<Polyline>> outlines;  // the layer's own masks, before cutting
    for (std::size_t i = begin; i < end; ++i)
      if (shapes[i].occludes) outlines.push_back(shapes[i].mask);
    if (!above.empty())
      for (std::size_t i = begin; i < end; ++i) shapes[i].mask = above.visible_part(shapes[i].mask);
    for (std::size_t i = begin, k = 0; i < end; ++i)
      if (shapes[i].occludes) above.paint(outlines[k++], shapes[i].halo);
    end = begin;
  }
}

}  // namespace burin::core
