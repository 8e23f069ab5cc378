// Internal to the SVG reader: the painting properties of an element (SVG 1.1 chapters 11, 13,
// 14) from its presentation attributes and style="", cascaded down the tree the way Inkscape
// renders them: the inherited ones pass to children, opacity multiplies down.
#pragma once
#include <pugixml.hpp>
#include <string>
#include <vector>

namespace burin::core::svg {

// An sRGB colour, components 0..1.
struct Rgb {
  double r = 0, g = 0, b = 0;
};
// Darkness over white paper: 1 - luminance (Rec. 709 weights on the sRGB values), as the
// width-from-image op reads a picture.
double darkness(const Rgb& c);
std::string hex(const Rgb& c);  // "#rrggbb"

// A fill or stroke paint: none, a colour, or a paint server (gradient) by id.
struct Paint {
  enum Kind { none, colour, server } kind = none;
  Rgb rgb;
  std::string server_id;  // url(#id)
};

struct Style {
  // inherited
  Paint fill{Paint::colour, {}, {}};  // SVG default: black
  Paint stroke;                       // default: none
  double fill_opacity = 1, stroke_opacity = 1;
  bool fill_evenodd = false;
  double stroke_width = 1;  // user units of the element
  std::vector<double> dasharray;
  double dashoffset = 0;
  bool visible = true;  // visibility
  bool clip_evenodd = false;
  // not inherited
  double opacity = 1;  // product of the element's and its ancestors' opacity
  bool display = true;
  std::string clip_path;  // url(#id) of this element only
};

// The computed style of `el` given its parent's. Throws SvgSyntaxError for a colour or number
// it cannot read, naming the property.
Style cascade(const Style& parent, const pugi::xml_node& el);
// One CSS colour: #rgb, #rrggbb, rgb(r, g, b) (numbers or percentages) or a CSS colour name.
// Throws SvgSyntaxError when it is none of those.
Rgb parse_colour(const std::string& text);
// The referenced id of "url(#id)" (or of "#id" in an href); "" when it is neither.
std::string url_id(const std::string& text);

}  // namespace burin::core::svg
