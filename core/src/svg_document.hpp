// Internal to the SVG importer: the document frame and element naming for messages.
#pragma once
#include <string>

#include "burin/core/svg_import.hpp"
#include "svg_geometry.hpp"

namespace burin::core::svg {

struct Frame {
  Affine to_mm;                        // user units of the root to scene millimetres
  double width_mm = 0, height_mm = 0;  // the canvas
};

Frame document_frame(const pugi::xml_node& svg);
bool is_hidden(const pugi::xml_node& element);        // display:none (Inkscape's "hide")
std::string describe(const pugi::xml_node& element);  // element "id", or its position
// Scene mm back to the root's user units (to_mm inverted); the layout's shape_ids left empty.
SvgLayout layout_to_user_units(const Affine& to_mm, const std::string& source);

}  // namespace burin::core::svg
