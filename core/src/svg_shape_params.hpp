// Internal to the SVG importer: hatching-shape parameters of a layer, from data-burin-*
// attributes and key=value words of its label (docs/inkscape.md, "Shape parameters").
#pragma once
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <string>

namespace burin::core::svg {

struct ShapeParams {
  std::string name;     // label without its key=value words, else the id
  nlohmann::json keys;  // scene JSON keys: width, spacing, direction, resolution, pen, step,
                        // occludes, halo
};

// Throws SvgSyntaxError naming the bad key or value.
ShapeParams shape_params(const pugi::xml_node& layer, int index);
// True when the layer sets any parameter (a data-burin-* attribute or a key=value label word).
bool has_shape_params(const pugi::xml_node& layer);

// Scene-wide keys from the root element's data-burin-occlusion and data-burin-halo (the scene
// loader checks their values); throws SvgSyntaxError for a halo that is no number.
nlohmann::json document_params(const pugi::xml_node& svg);

}  // namespace burin::core::svg
