// Plain geometry types shared by every module (host side: a polyline owns its points).
// Scene millimetres, origin top-left, y down.
#pragma once
#include <vector>

#include "burin/base/vec2.hpp"

namespace burin {

using Polyline = std::vector<Vec2>;  // open curve; for mask curves the closing edge is implicit

}  // namespace burin
