// Internal to the SVG importer (svg_*.cpp): affine transforms, the transform attribute, path
// data and its flattening into polylines within a tolerance. Syntax errors throw SvgSyntaxError;
// the importer adds the element id.
#pragma once
#include <pugixml.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::core::svg {

struct SvgSyntaxError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// x' = a x + c y + e, y' = b x + d y + f (the SVG matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  Affine operator*(const Affine& o) const;  // this after o: (this * o)(p) = this(o(p))
  double max_scale() const;                 // largest singular value of the linear part
};

// The transform attribute: a list of matrix translate scale rotate skewX skewY.
Affine parse_transform(std::string_view text);

struct Subpath {
  Polyline points;  // in the coordinates after `to_mm`, mm
  bool closed = false;
};

// Path data (M L H V C S Q T A Z, absolute and relative) flattened so that no point of the true
// curve is farther than `tolerance` (mm, after the transform) from the polyline.
std::vector<Subpath> flatten_path(std::string_view d, const Affine& to_mm, double tolerance);

// Numbers of a points="..." list (polyline, polygon).
std::vector<double> parse_number_list(std::string_view text);

// A length attribute ("10", "10px", "2mm", "1in", ...) in CSS pixels, the unit of SVG user
// space before viewBox scaling (96 px = 1 in = 25.4 mm). Percentages are rejected.
double parse_length(std::string_view text);
inline constexpr double kMmPerPx = 25.4 / 96;

// path, rect, circle, ellipse, line, polyline, polygon; false for other element names.
bool is_geometry(std::string_view element_name);
// The element's outline as flattened subpaths in mm (to_mm includes the element's transform).
std::vector<Subpath> element_subpaths(const pugi::xml_node& element, const Affine& to_mm,
                                      double tolerance);

}  // namespace burin::core::svg
