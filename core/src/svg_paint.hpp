// Internal to the SVG reader: what a fill paints at each point of the page, for flat colours
// and for linear / radial gradients (SVG 1.1 13.2), as colour and opacity in scene mm.
#pragma once
#include <pugixml.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "burin/base/geometry.hpp"
#include "svg_geometry.hpp"
#include "svg_style.hpp"

namespace burin::core::svg {

struct GradientStop {
  double offset = 0;  // 0..1
  Rgb rgb;
  double opacity = 1;
};

// A fill as a function of the page position: a flat colour, or a gradient's colour ramp over
// the parameter t, which a mm point maps to through the inverse of the gradient's frame.
class PaintField {
 public:
  PaintField(const Rgb& flat, double opacity);
  // A gradient element (its stops and attributes merged along xlink:href), drawn on an
  // element whose outline has bounding box `bbox_user` (user units, for objectBoundingBox
  // gradients) and whose user space maps to mm by `to_mm`. Throws SvgSyntaxError.
  PaintField(const pugi::xml_node& gradient,
             const std::unordered_map<std::string, pugi::xml_node>& ids, const Affine& to_mm,
             const BBox& bbox_user, double opacity);
  bool gradient() const { return kind_ != flat; }
  // Colour and opacity (times the element's) at a point, mm.
  Rgb colour_at(Vec2 p_mm, double* opacity) const;
  // The colour the ramp reaches at its darkest stop (a flat fill: its colour), to choose a pen.
  Rgb darkest() const;

 private:
  enum Kind { flat, linear, radial } kind_ = flat;
  std::vector<GradientStop> stops_;
  Affine from_mm_;  // mm -> gradient space
  Vec2 p1_, p2_;    // linear: start, end; radial: centre, (r, 0)
  double opacity_ = 1;
};

// Affine inverse; throws SvgSyntaxError for a singular matrix.
Affine inverse(const Affine& m);

}  // namespace burin::core::svg
