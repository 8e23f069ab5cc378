// The direction field's value type (paper Section 3), freestanding: the engine reads it.
#pragma once

namespace burin::core {

// Structure tensor [xx xy; xy yy] of a direction v = (x, y): xx = x^2, xy = x*y, yy = y^2 (Eq. 1).
struct Tensor {
  double xx = 0.5, xy = 0.5, yy = 0.5;  // default: the diagonal direction (1,1)/sqrt2
  constexpr bool operator==(const Tensor&) const = default;
};

}  // namespace burin::core
