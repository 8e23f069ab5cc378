// floor() to int for grid lookups. Without SSE4.1 std::floor is a libm call, which cost more
// than the rest of a cell lookup; clamping first keeps the conversion defined far off the grid.
#pragma once
#include <algorithm>

namespace burin::engine {

inline int floor_int(double v) {
  v = std::clamp(v, -1e9, 1e9);
  const int i = static_cast<int>(v);  // truncates toward zero
  return i - (v < i ? 1 : 0);
}

}  // namespace burin::engine
