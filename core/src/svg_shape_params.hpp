// Internal to the SVG importer: hatching-shape parameters of a layer, from data-burin-*
// attributes and key=value words of its label (docs/inkscape.md, "Shape parameters").
#pragma once
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <string>

namespace burin::svg {

struct ShapeParams {
  std::string name;     // label without its key=value words, else the id
  nlohmann::json keys;  // scene JSON keys: width, spacing, direction, resolution, pen, step
};

// Throws SvgSyntaxError naming the bad key or value.
ShapeParams shape_params(const pugi::xml_node& layer, int index);

}  // namespace burin::svg
