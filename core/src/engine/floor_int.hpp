// Grid lookups without libm: std::floor is a libm call without SSE4.1, which cost more than the
// rest of a cell lookup.
#pragma once
#include <algorithm>

namespace burin::core::engine {

// floor() to int; clamping first keeps the conversion defined far off the grid.
inline int floor_int(double v) {
  v = std::clamp(v, -1e9, 1e9);
  const int i = static_cast<int>(v);  // truncates toward zero
  return i - (v < i ? 1 : 0);
}

// The cell (0 .. n - 1) holding grid coordinate u (cell units from the grid origin), clamped to
// the grid: once u is clamped to [0, n - 1], truncation is floor.
inline int cell_index(double u, int n) {
  return static_cast<int>(std::clamp(u, 0.0, static_cast<double>(n - 1)));
}

}  // namespace burin::core::engine
