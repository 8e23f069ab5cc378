// An exact point-in-mask test for the property tests, independent of the engine's: CGAL's exact
// orientation predicate (filtered, falling back to exact arithmetic) decides on which side of
// each edge a point lies, so the answer is right for every double input, on edges included.
#pragma once
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::test {

enum class Side { inside, boundary, outside };

// Even-odd over all curves (closed, nested); `boundary` when p lies exactly on an edge.
Side exact_side(const std::vector<Polyline>& mask, Vec2 p);
// True if the closed segments a-b and c-d share a point (exact).
bool exact_segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

}  // namespace burin::test
