// The way back from an auto-mode drawing's marks into the drawing (docs/any-drawing.md): the
// document's user units and, per mark group, the element it came from, so that the Inkscape
// extension's Hatch shows an ordinary drawing's marks in place, as it does for burin layers.
#pragma once
#include <string>

#include "burin/core/scene.hpp"
#include "burin/core/svg_import.hpp"

namespace burin::core {

// `scene` as parse_svg_auto read it from `svg_text`: shape_ids holds the id of the element each
// shape (then each pen line) was drawn from, found by its name (the element's label, else its
// id; a crosshatch layer's "#k" and a line's "stroke " left out); "" where none matches.
SvgLayout svg_auto_layout(const std::string& svg_text, const std::string& source_name,
                          const Scene& scene);

}  // namespace burin::core
