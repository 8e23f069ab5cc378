// Internal to the SVG reader's auto mode: the painted objects of a drawing in paint order,
// each fill as its region (fill rule and clip path applied) and paint, each stroke as pen
// lines (dashes and clip path applied), in scene mm.
#pragma once
#include <pugixml.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "burin/base/geometry.hpp"
#include "svg_paint.hpp"

namespace burin::core::svg {

// How a fill's hatching runs (docs/any-drawing.md, "Direction").
struct DirectionChoice {
  enum Mode { angle, outline, long_axis } mode = angle;
  double degrees = 45;  // CCW on the page (angle mode)
};

struct PaintedFill {
  std::string name;              // label, else id, else position
  std::string where;             // the element, for messages (svg::describe)
  std::vector<Polyline> region;  // mask curves, even-odd, non-empty
  PaintField paint{Rgb{}, 1};    // colour and opacity (group opacity included)
  DirectionChoice direction;
};

struct PaintedStroke {
  std::string name;
  std::string where;
  std::vector<Polyline> lines;  // non-empty
  double width = 0;             // mm
  Rgb colour;
  double opacity = 1;
};

struct Painted {
  bool is_fill = true;
  std::size_t index = 0;  // into fills or strokes
};

struct PaintedDrawing {
  std::vector<PaintedFill> fills;
  std::vector<PaintedStroke> strokes;
  std::vector<Painted> order;  // bottom first
  std::vector<std::string> warnings;
};

// Reads every visible element under the root (display, visibility, opacity 0 skipped). Throws
// SvgSyntaxError-derived InputError naming the element; text still text is one message for all.
PaintedDrawing read_painted(const pugi::xml_node& root, const Affine& to_mm, double tolerance,
                            DirectionChoice document_direction, const std::string& file);

// "30", "outline", "long-axis"; throws SvgSyntaxError otherwise.
DirectionChoice parse_direction(const std::string& text);

}  // namespace burin::core::svg
