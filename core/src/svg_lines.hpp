// Internal to the SVG reader: strokes as pen lines, cut by their dash pattern and by the
// regions that clip them (a clip path) or cover them (fills painted later).
#pragma once
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::core::svg {

// The dashes of `line` (SVG 1.1 11.4): `pattern` of even length, lengths in mm along the line,
// the pattern starting `offset` mm in. An empty pattern returns the line itself.
std::vector<Polyline> dash_line(const Polyline& line, const std::vector<double>& pattern,
                                double offset);

// The pieces of `line` inside (keep_inside) or outside the even-odd region of closed `curves`.
std::vector<Polyline> cut_line(const Polyline& line, const std::vector<Polyline>& curves,
                               bool keep_inside);

// Even-odd point-in-region test for closed curves.
bool inside_region(Vec2 p, const std::vector<Polyline>& curves);

}  // namespace burin::core::svg
