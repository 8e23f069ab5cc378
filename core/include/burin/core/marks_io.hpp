// Marks files: the engine's output as JSON (exactly {"burin": 1, "marks": [{"shape": "NAME",
// "points": [[x, y, width], ...]}, ...]} in scene mm, a mark whose passes follow the width,
// Mark::passes_follow_width, with "passes_follow_width": true after its name) and as an SVG
// picture of the canvas with every mark drawn as its filled variable-width outline.
#pragma once
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/mark.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/svg_import.hpp"

namespace burin::core {

void write_marks_json(std::ostream& out, const std::vector<Mark>& marks);

// Reads a marks JSON file's text; throws InputError naming `source_name` and the JSON path.
std::vector<Mark> parse_marks_json(const std::string& text, const std::string& source_name);

struct MarksSvgOptions {
  bool show_mask = false;  // also draw every shape's mask curves (blue) and barriers (red)
  // The scene came from this SVG drawing: each shape's marks go in a group naming its layer
  // (data-burin-source="ID"), and the marks group says how scene mm map back to the drawing's
  // user units (data-burin-to-user-units="matrix(...)"), so they can be drawn into it.
  const SvgLayout* layout = nullptr;
  // (pen number, "#rrggbb") of a machine's pens: marks are drawn in their pen's colour, a pen
  // not listed in the first one's (as the writers and the simulator draw it). Empty: burin's
  // six colours (pen 1 black, 2 red, 3 blue, 4 green, 5 orange, 6 purple, then again).
  std::vector<std::pair<int, std::string>> pen_colours;
};

// Canvas-sized SVG in millimetres (width="210mm" viewBox="0 0 210 297").
void write_marks_svg(std::ostream& out, const std::vector<Mark>& marks, const Scene& scene,
                     const MarksSvgOptions& options = {});

// The closed outline of a mark: the spine offset by +-width/2 along its normals, left side
// forward then right side back; tips of zero width meet in a point (the visible taper).
Polyline mark_outline(const Mark& mark);

}  // namespace burin::core
